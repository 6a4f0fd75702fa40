add_library(robosim_scenarios STATIC
  params.cc
  check.cc
  runner.cc
  reference/rp_planar.cc
  reference/dh.cc
  reference/polar2r.cc
  reference/dh_lagrangian.cc
  reference/nao_left_arm.cc
)
target_link_libraries(robosim_scenarios
  PUBLIC robosim_controllers robosim_render nlohmann_json::nlohmann_json
  PRIVATE robosim_warnings yaml-cpp CLI11::CLI11)

# One binary per scenario; the list feeds scripts/robosim.sh run.
set(ROBOSIM_SCENARIOS
  rp_task_frame_fl
)
foreach(name ${ROBOSIM_SCENARIOS})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE robosim_scenarios robosim_warnings)
endforeach()
string(REPLACE ";" "\n" _scenario_lines "${ROBOSIM_SCENARIOS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/scenarios.txt "${_scenario_lines}\n")
set(ROBOSIM_SCENARIOS ${ROBOSIM_SCENARIOS} PARENT_SCOPE)
