add_subdirectory(reference)

# The declarative scenario API, the runner and every scenario (one file each); no rendering.
add_library(robosim_scenarios SHARED
  params_json.cc
  config_file.cc
  check.cc
  column.cc
  binding.cc
  run.cc
  runner.cc
  refiner.cc
  envelope.cc
  modes.cc
  planar_task_error.cc
  catalog.cc
  exercise_loader.cc
)
# One folder per scenario of the catalog (scenarios/catalog.def): scenarios/<name>/<name>.cc beside
# its test (<name>_test.cc, in scenarios_tests) and its golden final state (golden.json).
foreach(name ${ROBOSIM_SCENARIOS})
  target_sources(robosim_scenarios PRIVATE ${name}/${name}.cc)
endforeach()
target_link_libraries(robosim_scenarios
  PUBLIC robosim_sim robosim_controllers robosim_reference nlohmann_json::nlohmann_json
  PRIVATE robosim_warnings yaml-cpp)
robosim_layer(robosim_scenarios scenarios)
robosim_library(robosim_scenarios scenarios scenario_library)
robosim_pch(robosim_scenarios "<Eigen/Dense>" "<mujoco/mujoco.h>" "<nlohmann/json.hpp>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
