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

# plugin(NAME SOURCE [DEFINITIONS...]): libNAME.so, one law or one variant of it.
function(plugin name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
  target_link_libraries(${name} PRIVATE robosim::core)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -Wno-missing-field-initializers)
  if(ARGN)
    target_compile_definitions(${name} PRIVATE ${ARGN})
  endif()
endfunction()

# The exercises' laws, each right and each wrong in the way the comment at its top says.
plugin(my_fl task_frame_fl.cc)
plugin(my_fl_sign_flipped task_frame_fl.cc WRONG_DECOUPLING_SIGN)
plugin(my_pid pid.cc)
plugin(my_pid_half_kd pid.cc WRONG_HALF_KD)
plugin(my_slotine_li slotine_li.cc)
plugin(my_slotine_li_transposed slotine_li.cc WRONG_REGRESSOR_TRANSPOSED)
plugin(my_circle kinematic_task_frame.cc)
plugin(my_circle_printed_20 kinematic_task_frame.cc WRONG_PRINTED_LAW_20)

# Plug-ins that fail on purpose: at load time (one library each), and at run time (one library whose
# `fault` parameter picks the failure).
plugin(no_factory no_factory.cc)
plugin(wrong_abi wrong_abi.cc)
plugin(describe_throws describe_throws.cc)
plugin(not_a_law not_a_law.cc)
plugin(faulty faulty.cc)
