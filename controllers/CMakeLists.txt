# One file per controller, and the registry listing them. Builds on core only.
add_library(robosim_controllers SHARED
  registry.cc
  joint_set.cc
  task_frame_fl.cc
  pid.cc
  pd_iterative_feedforward.cc
  slotine_li.cc
  polar2r_payload_regressor.cc
  task_jacobian.cc
  kinematic_task_frame.cc
  null_space_gradient.cc
  min_norm_velocity.cc
  joint_velocity_tracking.cc
  energy_shaping.cc
  elastic_energy_shaping.cc
  task_priority_energy.cc
  computed_torque.cc
  guarded_controller.cc
  plugin_gate.cc
  plugin_loader.cc
)
target_link_libraries(robosim_controllers
  PUBLIC robosim_core
  PRIVATE robosim_warnings OpenSSL::Crypto ${CMAKE_DL_LIBS})
robosim_layer(robosim_controllers controllers)
robosim_library(robosim_controllers controllers controllers)
robosim_pch(robosim_controllers "<Eigen/Dense>" "<mujoco/mujoco.h>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
