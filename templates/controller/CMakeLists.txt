# @NAME@: a controller plug-in for robosim's exercises (made by robosim-new; see README.md).
cmake_minimum_required(VERSION 3.22)
project(@NAME@ CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# An installed robosim: cmake -DCMAKE_PREFIX_PATH=<its prefix> (not needed for /usr or /usr/local).
find_package(robosim 0.3 REQUIRED)

# The law, compiled once for the plug-in and its test.
add_library(@NAME@_law OBJECT @NAME@.cc)
set_target_properties(@NAME@_law PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(@NAME@_law PUBLIC robosim::core)

# The plug-in: build/lib@NAME@.so, which any exercise runs with
#   robosim NAME --controller build/lib@NAME@.so
add_library(@NAME@ MODULE $<TARGET_OBJECTS:@NAME@_law>)
set_target_properties(@NAME@ PROPERTIES PREFIX "lib")
target_link_libraries(@NAME@ PRIVATE robosim::core)

# Its unit test (GTest): build/@NAME@_test, or ctest --test-dir build.
option(BUILD_TESTING "build the unit test" ON)
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(@NAME@_test @NAME@_test.cc $<TARGET_OBJECTS:@NAME@_law>)
  target_link_libraries(@NAME@_test PRIVATE robosim::core GTest::gtest_main)
  # The installed models, which the test loads.
  target_compile_definitions(@NAME@_test PRIVATE ROBOSIM_MODELS_DIR="${robosim_DATA_DIR}/models")
  include(GoogleTest)
  gtest_discover_tests(@NAME@_test)
endif()
