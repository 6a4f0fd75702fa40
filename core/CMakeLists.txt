# The controller contract, the task, parameters and the model view: MuJoCo + Eigen only; every other layer builds on it.
add_library(robosim_core STATIC
  params.cc
  model_terms.cc
  trajectory.cc
  joint_references.cc
  task_frame.cc
  min_time_trajectory.cc
)
target_link_libraries(robosim_core
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE robosim_warnings)
robosim_layer(robosim_core core)
robosim_pch(robosim_core "<Eigen/Dense>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
