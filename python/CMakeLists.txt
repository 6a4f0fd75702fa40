# The Python module (import robosim): pybind11 over the scenario library and the scenario binaries'
# own code path (app/embedded_run.h). Built when pybind11 and NumPy are there (Debian's pybind11-dev
# and python3-numpy: the setup script installs them); build/python is then the folder to put on
# PYTHONPATH, and `cmake --install` puts the package where the system's python3 finds it.
# Debian's python3 (the one with python3-numpy) rather than another one first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "robosim: no Python module (needs pybind11-dev and python3-numpy: bash scripts/install-deps.sh)")
  set(ROBOSIM_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(ROBOSIM_PYTHON_BUILT ON PARENT_SCOPE)
set(ROBOSIM_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)

pybind11_add_module(robosim_python MODULE module.cc py_controller.cc py_views.cc)
set_target_properties(robosim_python PROPERTIES
  OUTPUT_NAME _robosim
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/robosim"
  # Installed: lib/python3.X/dist-packages/robosim/ -> lib/
  INSTALL_RPATH "$ORIGIN/../../..")
robosim_layer(robosim_python python)
target_link_libraries(robosim_python PRIVATE robosim_app robosim_scenarios robosim_controllers robosim_warnings)
# The package's Python files beside the module, copied whenever they change.
set(robosim_python_files robosim/__init__.py)
foreach(f IN LISTS robosim_python_files)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}" COMMAND ${CMAKE_COMMAND} -E copy
                     "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${CMAKE_CURRENT_BINARY_DIR}/${f}" DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND robosim_python_outputs "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
add_custom_target(robosim_python_files ALL DEPENDS ${robosim_python_outputs})
add_dependencies(robosim_python robosim_python_files)

# Where Debian's python3 looks for a prefix's packages: <prefix>/lib/python3.X/dist-packages.
set(ROBOSIM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the robosim package, relative to the prefix")
install(TARGETS robosim_python LIBRARY DESTINATION "${ROBOSIM_PYTHON_INSTALL_DIR}/robosim")
install(FILES ${robosim_python_files} DESTINATION "${ROBOSIM_PYTHON_INSTALL_DIR}/robosim")
