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

# build/@NAME@: the exercise with robosim's standard command line (--help, --set, --check, --render,
# --controller, summary.json, report.html, the exit codes).
add_executable(@NAME@ @NAME@.cc)
target_link_libraries(@NAME@ PRIVATE robosim::scenarios)
