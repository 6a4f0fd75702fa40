# The top layer: the command line of the scenario binaries (runs, renders, writes, exit codes).
add_library(robosim_app STATIC cli.cc output_lock.cc)
target_link_libraries(robosim_app
  PUBLIC robosim_run_render robosim_scenarios
  PRIVATE robosim_report robosim_warnings CLI11::CLI11)
robosim_layer(robosim_app app)

# One binary per scenario of the catalog; the list feeds scripts/robosim.sh run.
set(ROBOSIM_SCENARIOS rp_task_frame_fl mass_pulley_pid mass_pulley_ilc polar2r_adaptive
  planar3r_joint_range planar3r_task_frame planar2r_circle
  rp_min_time spatial4r_kinematics nao_left_arm energy_decay
  task_priority_energy elastic_joint_energy ft_contact)
foreach(name ${ROBOSIM_SCENARIOS})
  add_executable(${name} scenario_main.cc)
  target_compile_definitions(${name} PRIVATE ROBOSIM_SCENARIO_NAME="${name}")
  target_link_libraries(${name} PRIVATE robosim_app robosim_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/scenarios)
endforeach()
string(REPLACE ";" "\n" _scenario_lines "${ROBOSIM_SCENARIOS}")
file(WRITE ${CMAKE_BINARY_DIR}/scenarios/scenarios.txt "${_scenario_lines}\n")
set(ROBOSIM_SCENARIOS ${ROBOSIM_SCENARIOS} PARENT_SCOPE)
