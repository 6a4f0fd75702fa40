# The controller contract, the task, parameters and the model view: MuJoCo + Eigen only; every other layer builds on it.
add_library(robosim_core SHARED
  params.cc
  model_terms.cc
  trajectory.cc
  joint_references.cc
  task_frame.cc
  min_time_trajectory.cc
  install_dirs.cc
  allocation_count.cc
  bounded_file.cc
)
target_link_libraries(robosim_core
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE robosim_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(robosim_core PRIVATE ROBOSIM_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
                           ROBOSIM_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
robosim_layer(robosim_core core)
robosim_library(robosim_core core core)
# Its headers are C++17: so is every project that links it (an outside plug-in too).
target_compile_features(robosim_core PUBLIC cxx_std_17)
robosim_pch(robosim_core "<Eigen/Dense>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
