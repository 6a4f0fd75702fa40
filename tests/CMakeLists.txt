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
# ROBOSIM_SCENARIOS_DIR: scenarios/, whose folder of each exercise holds its golden.json.
# ROBOSIM_OUTSIDE_DIR: the outside projects' folder (below).
set(ROBOSIM_TEST_DEFINITIONS ROBOSIM_BINARY_DIR="${PROJECT_BINARY_DIR}" ROBOSIM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    ROBOSIM_OUTSIDE_DIR="${PROJECT_BINARY_DIR}/outside")
target_compile_definitions(robosim_test_pch PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
robosim_pch(robosim_test_pch "<gtest/gtest.h>" "<Eigen/Dense>" "<nlohmann/json.hpp>" "<mujoco/mujoco.h>"
            "<string>" "<vector>" "<memory>" "<functional>" "<cmath>" "<filesystem>" "<fstream>" "<sstream>")

# What the scenario tests share (running a binary, reading its summary.json and log.csv), compiled once
# rather than in every test file.
add_library(robosim_test_support STATIC support/run_binary.cc)
target_include_directories(robosim_test_support PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(robosim_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json PRIVATE robosim_warnings)
target_compile_definitions(robosim_test_support PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
target_compile_options(robosim_test_support PRIVATE ${ROBOSIM_TEST_OPTIMIZATION})
target_link_libraries(robosim_test_support PRIVATE Eigen3::Eigen mujoco::mujoco)  # the precompiled header's
if(ROBOSIM_PCH)
  target_precompile_headers(robosim_test_support REUSE_FROM robosim_test_pch)
endif()

# robosim_test(NAME SOURCES files... LIBS libs... [DEFAULT_RUNS]): one gtest binary per folder of
# tests/ (the files of a folder test one layer), each test a CTest entry. Its files are compiled in
# batches of 8 as one translation unit each (a unity build: gtest, Eigen and json templates instantiated
# once per batch), so file-local names must differ between the files of a folder. DEFAULT_RUNS: its
# tests read the scenarios' default runs (the fixture below), made first. OUTSIDE: its tests run the
# outside projects (the fixture at the end), built first.
function(robosim_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DEFAULT_RUNS;OUTSIDE" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} robosim_test_support GTest::gtest GTest::gtest_main
                        robosim_warnings Eigen3::Eigen nlohmann_json::nlohmann_json mujoco::mujoco)
  # Tests sit above every layer; they reach tests/support/ through the source root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # The same definitions as the precompiled header's: GCC uses it only then.
  target_compile_definitions(${name} PRIVATE ${ROBOSIM_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${ROBOSIM_TEST_OPTIMIZATION})
  if(ROBOSIM_PCH)
    target_precompile_headers(${name} REUSE_FROM robosim_test_pch)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  set(props WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  if(arg_DEFAULT_RUNS)
    add_dependencies(${name} robosim_scenario_links)
  endif()
  if(arg_OUTSIDE)
    gtest_discover_tests(${name} ${props} PROPERTIES FIXTURES_REQUIRED outside_projects)
  elseif(ROBOSIM_TEST_ENVIRONMENT AND arg_DEFAULT_RUNS)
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

# The test files of one folder of tests/ (a new file there is picked up at the next configure).
function(robosim_test_files out folder)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  set(${out} ${files} PARENT_SCOPE)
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
  set(_dir ${PROJECT_BINARY_DIR}/scenario_defaults/${name})
  add_test(NAME scenario_defaults/${name}
    COMMAND sh -c "rm -rf \"$1\" && exec \"$2\" --check --render none --out \"$1\"" sh ${_dir}
            ${PROJECT_BINARY_DIR}/scenarios/${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario_defaults/${name} PROPERTIES FIXTURES_SETUP scenario_defaults)
  if(ROBOSIM_TEST_ENVIRONMENT)
    set_tests_properties(scenario_defaults/${name} PROPERTIES ENVIRONMENT "${ROBOSIM_TEST_ENVIRONMENT}")
  endif()
endforeach()

# The allocation counter of the conformance tests: the binaries' own hook (app/allocation_hook.cc),
# linked into the test executables as object files (so that its malloc interposes libc's).
add_library(robosim_test_alloc OBJECT support/alloc_counter.cc)
target_include_directories(robosim_test_alloc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(robosim_test_alloc PRIVATE robosim_core)

robosim_test_files(_core core)
robosim_test(core_tests SOURCES ${_core} LIBS robosim_sim robosim_reference robosim_test_alloc robosim_allocation_hook)
robosim_test_files(_sim sim)
robosim_test(sim_tests SOURCES ${_sim} LIBS robosim_sim robosim_controllers robosim_reference Threads::Threads)
robosim_test_files(_controllers controllers)
robosim_test(controllers_tests SOURCES ${_controllers}
             LIBS robosim_controllers robosim_sim robosim_reference robosim_test_alloc robosim_allocation_hook)
robosim_test_files(_reference reference)
robosim_test(reference_tests SOURCES ${_reference} LIBS robosim_reference)
robosim_test_files(_models models)
robosim_test(models_tests SOURCES ${_models} LIBS robosim_sim robosim_reference PkgConfig::URDFDOM)
# The scenario tests start the scenario binaries (build/scenarios/<name>) and read their default runs:
# the generic ones of tests/scenarios/ and each exercise's own, scenarios/<name>/<name>_test.cc.
robosim_test_files(_scenarios scenarios)
foreach(name ${ROBOSIM_SCENARIOS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/scenarios/${name}/${name}_test.cc)
    list(APPEND _scenarios ${PROJECT_SOURCE_DIR}/scenarios/${name}/${name}_test.cc)
  endif()
endforeach()
robosim_test(scenarios_tests SOURCES ${_scenarios} LIBS robosim_app DEFAULT_RUNS)
robosim_test_files(_app app)
robosim_test(app_tests SOURCES ${_app} LIBS robosim_app)
robosim_test_files(_render render)
robosim_test(render_tests SOURCES ${_render} LIBS robosim_run_render robosim_render robosim_sim robosim_scenarios PkgConfig::FFMPEG)
robosim_test_files(_sweep sweep)
robosim_test(sweep_tests SOURCES ${_sweep} LIBS robosim_sweep)
add_dependencies(sweep_tests sweep)
robosim_test_files(_tools tools)
robosim_test(tools_tests SOURCES ${_tools})
add_dependencies(tools_tests report)
add_subdirectory(report)

# The independent derivations of the figures the scenario tests hard-code (docs/derivations/, Python's
# standard library only): each script must still agree with its test's values.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB _derivations RELATIVE ${PROJECT_SOURCE_DIR}/docs/derivations ${PROJECT_SOURCE_DIR}/docs/derivations/*.py)
list(REMOVE_ITEM _derivations common.py check_all.py)
foreach(script ${_derivations})
  string(REPLACE ".py" "" _name ${script})
  add_test(NAME derivations/${_name} COMMAND ${Python3_EXECUTABLE} -B ${PROJECT_SOURCE_DIR}/docs/derivations/${script}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(derivations/${_name} PROPERTIES LABELS derivations TIMEOUT 120)
endforeach()

# Outside projects (docs/user/own-controller.md): the build installed into build/outside/prefix,
# then, against that prefix only, the plug-ins of tests/plugins/ and both robosim-new templates built
# by a fresh CMake (tests/outside/outside_build.sh); the tests of tests/outside/ run them with the
# installed robosim.
set(_outside ${PROJECT_BINARY_DIR}/outside)
set(_outside_script ${CMAKE_CURRENT_SOURCE_DIR}/outside/outside_build.sh)
add_test(NAME outside/install COMMAND bash ${_outside_script} install ${PROJECT_BINARY_DIR} ${_outside})
add_test(NAME outside/plugins COMMAND bash ${_outside_script} plugins ${PROJECT_SOURCE_DIR} ${_outside} ${CMAKE_CXX_COMPILER})
add_test(NAME outside/templates COMMAND bash ${_outside_script} templates ${_outside} ${CMAKE_CXX_COMPILER})
add_test(NAME outside/subproject COMMAND bash ${_outside_script} subproject ${PROJECT_SOURCE_DIR} ${_outside} ${CMAKE_CXX_COMPILER})
set_tests_properties(outside/subproject PROPERTIES FIXTURES_REQUIRED outside_prefix TIMEOUT 120)
# A high COST starts them first, so that the outside builds overlap the rest of the suite.
set_tests_properties(outside/install PROPERTIES FIXTURES_SETUP outside_prefix TIMEOUT 120 COST 10000)
set_tests_properties(outside/plugins PROPERTIES FIXTURES_REQUIRED outside_prefix FIXTURES_SETUP outside_projects
                     TIMEOUT 600 COST 9000)
set_tests_properties(outside/templates PROPERTIES FIXTURES_REQUIRED outside_prefix FIXTURES_SETUP outside_projects
                     TIMEOUT 600 COST 9000)
robosim_test_files(_outside_tests outside)
robosim_test(outside_tests SOURCES ${_outside_tests} OUTSIDE)

# The Python module's tests (tests/python/, pytest from Debian): one ctest test per file, with the
# module of this build on PYTHONPATH; they compare with the scenario binaries' default runs.
if(ROBOSIM_PYTHON_BUILT)
  file(GLOB _python_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${_python_tests})
    string(REPLACE ".py" "" _name ${file})
    add_test(NAME python/${_name}
             COMMAND ${ROBOSIM_PYTHON_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    # COST: the longest files (15-20 s each) start early, as the outside builds do.
    set_tests_properties(python/${_name} PROPERTIES LABELS python TIMEOUT 600 COST 8000 FIXTURES_REQUIRED scenario_defaults
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROBOSIM_BINARY_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;${ROBOSIM_TEST_ENVIRONMENT}")
  endforeach()
  set_tests_properties(python/test_installed PROPERTIES FIXTURES_REQUIRED "scenario_defaults;outside_prefix")
  # The same statuses at every door, plug-ins among the inputs; the outside exercise at every door.
  set_tests_properties(python/test_doors python/test_exercise_plugin PROPERTIES FIXTURES_REQUIRED "scenario_defaults;outside_projects")
endif()

# The documentation's tests: the lists that repeat the catalog, and every command the docs show.
add_subdirectory(docs)

# The layout's own rules: no function in app/, tools/, sweep/ or report/ longer than 100 lines.
add_test(NAME layout/function_length COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/layout/function_length.py
         ${PROJECT_SOURCE_DIR})
