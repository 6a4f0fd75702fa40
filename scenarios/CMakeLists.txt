add_subdirectory(reference)

# The declarative scenario API, the runner and every scenario (one file each); no rendering.
add_library(robosim_scenarios STATIC
  params_json.cc
  config_file.cc
  check.cc
  binding.cc
  run.cc
  runner.cc
  envelope.cc
  modes.cc
  planar_task_error.cc
  catalog.cc
  rp_task_frame_fl.cc
  mass_pulley_pid.cc
  mass_pulley_ilc.cc
  polar2r_adaptive.cc
  planar3r_joint_range.cc
  planar3r_task_frame.cc
  planar2r_circle.cc
  rp_min_time.cc
  spatial4r_kinematics.cc
  nao_left_arm.cc
  energy_decay.cc
  task_priority_energy.cc
  elastic_joint_energy.cc
  ft_contact.cc
)
target_link_libraries(robosim_scenarios
  PUBLIC robosim_sim robosim_controllers robosim_reference nlohmann_json::nlohmann_json
  PRIVATE robosim_warnings yaml-cpp)
robosim_layer(robosim_scenarios scenarios)
