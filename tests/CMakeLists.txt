include(GoogleTest)

# robosim_test(NAME SOURCE LIBS...): one gtest binary per test file, each test a CTest entry.
function(robosim_test name source)
  add_executable(${name} ${source} ${ROBOSIM_TEST_EXTRA_${name}})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main robosim_warnings)
  target_compile_definitions(${name} PRIVATE
    ROBOSIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
    ROBOSIM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

robosim_test(model_loader_test sim/model_loader_test.cc robosim_sim)
robosim_test(model_terms_test sim/model_terms_test.cc robosim_sim)
robosim_test(trajectory_test sim/trajectory_test.cc robosim_sim)
robosim_test(second_order_response_test sim/second_order_response_test.cc robosim_sim)
robosim_test(simulation_test sim/simulation_test.cc robosim_sim Threads::Threads)
robosim_test(recorder_test sim/recorder_test.cc robosim_sim)
robosim_test(rp_planar_model_test models/rp_planar_model_test.cc robosim_scenarios PkgConfig::URDFDOM)
robosim_test(task_frame_fl_test controllers/task_frame_fl_test.cc robosim_scenarios)
target_sources(task_frame_fl_test PRIVATE support/alloc_counter.cc)
robosim_test(controller_conformance_test controllers/conformance_test.cc robosim_controllers)
robosim_test(params_test scenarios/params_test.cc robosim_scenarios)
robosim_test(rp_task_frame_fl_test scenarios/rp_task_frame_fl_test.cc robosim_scenarios)
robosim_test(render_test render/render_test.cc robosim_render PkgConfig::FFMPEG)
add_dependencies(rp_task_frame_fl_test ${ROBOSIM_SCENARIOS})
