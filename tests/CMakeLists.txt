include(GoogleTest)

# The test files' own code needs no more than -O1 (what they test is built with the project's flags):
# half the code generation of -O2.
set(ROBOSIM_TEST_OPTIMIZATION -O1)
# Every test file includes gtest and most Eigen and nlohmann/json: one precompiled header for all,
# built with this target (the same definitions and options as a test) and reused by each test.
add_library(robosim_test_pch OBJECT support/precompiled.cc)
target_link_libraries(robosim_test_pch PRIVATE GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json mujoco::mujoco
                      robosim_warnings)
target_compile_options(robosim_test_pch PRIVATE ${ROBOSIM_TEST_OPTIMIZATION})
set(ROBOSIM_TEST_DEFINITIONS ROBOSIM_BINARY_DIR="${CMAKE_BINARY_DIR}" ROBOSIM_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/golden")
target_compile_definitions(robosim_test_pch PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
robosim_pch(robosim_test_pch "<gtest/gtest.h>" "<Eigen/Dense>" "<nlohmann/json.hpp>" "<mujoco/mujoco.h>"
            "<string>" "<vector>" "<memory>" "<functional>" "<cmath>" "<filesystem>" "<fstream>" "<sstream>")

# What the scenario tests share (running a binary, reading its summary.json and log.csv), compiled once
# rather than in every test file.
add_library(robosim_test_support STATIC support/run_binary.cc)
target_include_directories(robosim_test_support PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(robosim_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json PRIVATE robosim_warnings)
target_compile_definitions(robosim_test_support PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
target_compile_options(robosim_test_support PRIVATE ${ROBOSIM_TEST_OPTIMIZATION})
target_link_libraries(robosim_test_support PRIVATE Eigen3::Eigen mujoco::mujoco)  # the precompiled header's
if(ROBOSIM_PCH)
  target_precompile_headers(robosim_test_support REUSE_FROM robosim_test_pch)
endif()

# robosim_test(NAME SOURCE LIBS... [DEFAULT_RUNS]): one gtest binary per test file, each test a CTest
# entry. DEFAULT_RUNS: its tests read the scenarios' default runs (the fixture below), made first.
function(robosim_test name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "DEFAULT_RUNS" "" "")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} robosim_test_support GTest::gtest GTest::gtest_main
                        robosim_warnings Eigen3::Eigen nlohmann_json::nlohmann_json mujoco::mujoco)
  # Tests sit above every layer; they reach tests/support/ through the source root.
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  # The same definitions as the precompiled header's: GCC uses it only then.
  target_compile_definitions(${name} PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${ROBOSIM_TEST_OPTIMIZATION})
  if(ROBOSIM_PCH)
    target_precompile_headers(${name} REUSE_FROM robosim_test_pch)
  endif()
  set(props WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  if(arg_DEFAULT_RUNS)
    add_dependencies(${name} robosim_scenario_links)
  endif()
  if(ROBOSIM_TEST_ENVIRONMENT AND arg_DEFAULT_RUNS)
    gtest_discover_tests(${name} ${props}
                         PROPERTIES ENVIRONMENT "${ROBOSIM_TEST_ENVIRONMENT}" FIXTURES_REQUIRED scenario_defaults)
  elseif(ROBOSIM_TEST_ENVIRONMENT)
    gtest_discover_tests(${name} ${props} PROPERTIES ENVIRONMENT "${ROBOSIM_TEST_ENVIRONMENT}")
  elseif(arg_DEFAULT_RUNS)
    gtest_discover_tests(${name} ${props} PROPERTIES FIXTURES_REQUIRED scenario_defaults)
  else()
    gtest_discover_tests(${name} ${props})
  endif()
endfunction()

# The sanitizer build's runtime options, inherited by the scenario binaries the tests start.
set(ROBOSIM_TEST_ENVIRONMENT "")
if(ROBOSIM_SANITIZE)
  set(ROBOSIM_TEST_ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")
endif()

# Each scenario's default run, once per suite (the fixture scenario_defaults): the tests about the
# defaults read build/scenario_defaults/<name>/ (tests/support/run_binary.h, defaultRun) instead of
# running them again. With --check and without --quiet: a default check that fails fails this test,
# with the checks listed.
foreach(name ${ROBOSIM_SCENARIOS})
  set(_dir ${CMAKE_BINARY_DIR}/scenario_defaults/${name})
  add_test(NAME scenario_defaults/${name}
    COMMAND sh -c "rm -rf \"$1\" && exec \"$2\" --check --render none --out \"$1\"" sh ${_dir}
            ${CMAKE_BINARY_DIR}/scenarios/${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(scenario_defaults/${name} PROPERTIES FIXTURES_SETUP scenario_defaults)
  if(ROBOSIM_TEST_ENVIRONMENT)
    set_tests_properties(scenario_defaults/${name} PROPERTIES ENVIRONMENT "${ROBOSIM_TEST_ENVIRONMENT}")
  endif()
endforeach()

add_library(robosim_test_alloc STATIC support/alloc_counter.cc)
target_include_directories(robosim_test_alloc PRIVATE ${CMAKE_SOURCE_DIR})

robosim_test(model_terms_test core/model_terms_test.cc robosim_sim robosim_reference robosim_test_alloc)
robosim_test(trajectory_test core/trajectory_test.cc robosim_core)
robosim_test(joint_references_test core/joint_references_test.cc robosim_core)
robosim_test(readme_example_test core/readme_example_test.cc robosim_sim)

robosim_test(model_loader_test sim/model_loader_test.cc robosim_sim)
robosim_test(simulation_test sim/simulation_test.cc robosim_sim robosim_reference Threads::Threads)
robosim_test(integration_order_test sim/integration_order_test.cc robosim_sim robosim_controllers robosim_reference)
robosim_test(lifecycle_test sim/lifecycle_test.cc robosim_sim)
robosim_test(recorder_test sim/recorder_test.cc robosim_sim)

robosim_test(controller_conformance_test controllers/conformance_test.cc robosim_controllers robosim_sim robosim_test_alloc)
robosim_test(task_frame_fl_test controllers/task_frame_fl_test.cc robosim_controllers robosim_sim robosim_reference)
robosim_test(pid_test controllers/pid_test.cc robosim_controllers robosim_sim)
robosim_test(pd_iterative_feedforward_test controllers/pd_iterative_feedforward_test.cc robosim_controllers robosim_sim)
robosim_test(slotine_li_test controllers/slotine_li_test.cc robosim_controllers robosim_sim robosim_reference)

robosim_test(second_order_response_test reference/second_order_response_test.cc robosim_reference)
robosim_test(linear_system_test reference/linear_system_test.cc robosim_reference)
robosim_test(mass_pulley_reference_test reference/mass_pulley_test.cc robosim_reference)

robosim_test(rp_planar_model_test models/rp_planar_model_test.cc robosim_sim robosim_reference PkgConfig::URDFDOM)
robosim_test(polar2r_model_test models/polar2r_model_test.cc robosim_sim robosim_reference PkgConfig::URDFDOM)
robosim_test(mass_pulley_model_test models/mass_pulley_model_test.cc robosim_sim)
robosim_test(spatial4r_model_test models/spatial4r_model_test.cc robosim_sim robosim_reference PkgConfig::URDFDOM)
robosim_test(planar_model_test models/planar_model_test.cc robosim_sim robosim_reference PkgConfig::URDFDOM)
robosim_test(elastic_joint_ft_model_test models/elastic_joint_ft_model_test.cc robosim_sim robosim_reference)
robosim_test(nao_left_arm_model_test models/nao_left_arm_model_test.cc robosim_sim robosim_reference PkgConfig::URDFDOM)
robosim_test(urdf_twins_test models/urdf_twins_test.cc robosim_sim PkgConfig::URDFDOM)

robosim_test(params_test core/params_test.cc robosim_core)
robosim_test(config_file_test scenarios/config_file_test.cc robosim_scenarios)
robosim_test(runner_test scenarios/runner_test.cc robosim_scenarios)
robosim_test(scenario_binaries_test scenarios/scenario_binaries_test.cc robosim_app DEFAULT_RUNS)
robosim_test(controller_choice_test scenarios/controller_choice_test.cc robosim_scenarios)
robosim_test(rp_task_frame_fl_test scenarios/rp_task_frame_fl_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(mass_pulley_pid_test scenarios/mass_pulley_pid_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(mass_pulley_ilc_test scenarios/mass_pulley_ilc_test.cc robosim_scenarios)
robosim_test(polar2r_adaptive_test scenarios/polar2r_adaptive_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(planar3r_joint_range_test scenarios/planar3r_joint_range_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(planar3r_task_frame_test scenarios/planar3r_task_frame_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(planar2r_circle_test scenarios/planar2r_circle_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(rp_min_time_test scenarios/rp_min_time_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(spatial4r_kinematics_test scenarios/spatial4r_kinematics_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(nao_left_arm_test scenarios/nao_left_arm_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(energy_decay_test scenarios/energy_decay_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(task_priority_energy_test scenarios/task_priority_energy_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(elastic_joint_energy_test scenarios/elastic_joint_energy_test.cc robosim_scenarios DEFAULT_RUNS)
robosim_test(ft_contact_test scenarios/ft_contact_test.cc robosim_scenarios DEFAULT_RUNS)
# Every scenario test starts the scenarios (build/scenarios/<name>).
foreach(t config_file_test runner_test controller_choice_test mass_pulley_ilc_test)
  add_dependencies(${t} robosim_scenario_links)
endforeach()

robosim_test(run_status_test app/run_status_test.cc robosim_app)

robosim_test(render_test render/render_test.cc robosim_render robosim_sim PkgConfig::FFMPEG)
robosim_test(report_cli_test tools/report_cli_test.cc)
add_dependencies(report_cli_test report)
robosim_test(rgb_to_yuv_test render/rgb_to_yuv_test.cc robosim_render PkgConfig::FFMPEG)
add_subdirectory(report)

# The independent derivations of the figures the scenario tests hard-code (docs/derivations/, Python's
# standard library only): each script must still agree with its test's values.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB _derivations RELATIVE ${CMAKE_SOURCE_DIR}/docs/derivations ${CMAKE_SOURCE_DIR}/docs/derivations/*.py)
list(REMOVE_ITEM _derivations common.py check_all.py)
foreach(script ${_derivations})
  string(REPLACE ".py" "" _name ${script})
  add_test(NAME derivations/${_name} COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_SOURCE_DIR}/docs/derivations/${script}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(derivations/${_name} PROPERTIES LABELS derivations TIMEOUT 120)
endforeach()
