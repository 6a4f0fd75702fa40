# Controller plug-ins built OUTSIDE robosim's tree, against an installed robosim only (the suite
# installs the build into a temporary prefix and configures this project with a fresh CMake that
# is given that prefix and nothing else: tests/plugins/CMakeLists.txt in the parent suite). Each is
# what a student or a teacher would write: a correct re-implementation of an exercise's law, a wrong
# one a teacher would recognise, or a plug-in that misbehaves on purpose.
cmake_minimum_required(VERSION 3.22)
project(robosim_outside_plugins CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(robosim 0.3 REQUIRED)

# plugin(NAME SOURCE): libNAME.so. Every plug-in parses the same robosim headers (Eigen, MuJoCo): one
# precompiled header for all of them (the wrong variants are files of their own that define a macro
# and include the right law's file, so that every target has the same flags).
set(_flags -Wall -Wextra -Werror -Wno-missing-field-initializers)
add_library(plugin_pch OBJECT precompiled.cc)
set_target_properties(plugin_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(plugin_pch PRIVATE robosim::core)
target_compile_options(plugin_pch PRIVATE ${_flags})
target_precompile_headers(plugin_pch PRIVATE <core/plugin.h> <core/errors.h>)
function(plugin name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
  target_link_libraries(${name} PRIVATE robosim::core)
  target_compile_options(${name} PRIVATE ${_flags})
  target_precompile_headers(${name} REUSE_FROM plugin_pch)
endfunction()

# The exercises' laws, each right and each wrong in the way the comment at its top says.
plugin(my_fl task_frame_fl.cc)
plugin(my_fl_sign_flipped task_frame_fl_sign_flipped.cc)
plugin(my_pid pid.cc)
plugin(my_pid_half_kd pid_half_kd.cc)
plugin(my_slotine_li slotine_li.cc)
plugin(my_slotine_li_transposed slotine_li_transposed.cc)
plugin(my_circle kinematic_task_frame.cc)
plugin(my_circle_printed_20 kinematic_task_frame_printed_20.cc)

# Plug-ins that fail on purpose: at load time (one library each; the first two include no robosim
# header), and at run time (one library whose `fault` parameter picks the failure).
plugin(describe_throws describe_throws.cc)
plugin(not_a_law not_a_law.cc)
plugin(faulty faulty.cc)
add_library(no_factory MODULE no_factory.cc)
add_library(wrong_abi MODULE wrong_abi.cc)
set_target_properties(no_factory wrong_abi PROPERTIES PREFIX "lib")

# Exercise plug-ins (scenarios/exercise_plugin.h), linking robosim::scenarios: a good one whose model
# lies beside the library (models/ is copied next to it), and the same with a misspelt declared read.
file(COPY models DESTINATION ${CMAKE_CURRENT_BINARY_DIR})
foreach(exercise exercise_drop exercise_drop_misspelt_read)
  add_library(${exercise} MODULE ${exercise}.cc)
  set_target_properties(${exercise} PROPERTIES PREFIX "lib")
  target_link_libraries(${exercise} PRIVATE robosim::scenarios)
  target_compile_options(${exercise} PRIVATE ${_flags})
endforeach()
