# @NAME@: an exercise of one's own on robosim (made by robosim-new; see README.md).
cmake_minimum_required(VERSION 3.22)
project(@NAME@ CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# An installed robosim: cmake -DCMAKE_PREFIX_PATH=<its prefix> (not needed for /usr or /usr/local).
find_package(robosim 0.3 REQUIRED)

# The exercise compiled once, for both the plug-in and the program below.
add_library(@NAME@_object OBJECT @NAME@.cc)
set_target_properties(@NAME@_object PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(@NAME@_object PRIVATE robosim::scenarios)

# build/lib@NAME@.so: the exercise as a plug-in, run by its path at every door with robosim's standard
# command line (--help, --set, --check, --render, --controller, summary.json, report.html, the exit
# codes): robosim build/lib@NAME@.so, robosim-sweep build/lib@NAME@.so --grid ..., robosim.run(...).
add_library(@NAME@_exercise MODULE $<TARGET_OBJECTS:@NAME@_object>)
set_target_properties(@NAME@_exercise PROPERTIES OUTPUT_NAME @NAME@)
target_link_libraries(@NAME@_exercise PRIVATE robosim::scenarios)

# build/@NAME@: the same exercise as a program of its own (@NAME@_main.cc: its one-line main).
add_executable(@NAME@ @NAME@_main.cc $<TARGET_OBJECTS:@NAME@_object>)
target_link_libraries(@NAME@ PRIVATE robosim::scenarios)
