cmake_minimum_required(VERSION 3.22)
project(robosim VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# A sanitizer build: -DROBOSIM_SANITIZE=address,undefined (README, "Sanitizer build"). Every target,
# tests and scenario binaries included; LeakSanitizer's suppressions for third-party libraries are in
# tests/sanitizers/lsan.supp (ctest passes them).
set(ROBOSIM_SANITIZE "" CACHE STRING "comma-separated -fsanitize= list, e.g. address,undefined (empty: none)")
if(ROBOSIM_SANITIZE)
  add_compile_options(-fsanitize=${ROBOSIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${ROBOSIM_SANITIZE})
endif()

# Warnings for our code only (third-party headers are included as SYSTEM by their targets).
add_library(robosim_warnings INTERFACE)
# Partial aggregate initialization (plot series, scenario info) is idiomatic here, so that one
# -Wextra warning is off; everything else of -Wall -Wextra stays on.
target_compile_options(robosim_warnings INTERFACE -Wall -Wextra -Wno-missing-field-initializers)

# The front end spends most of a file's compile time parsing the third-party headers (Eigen,
# nlohmann/json, gtest): each target parses them once, into a precompiled header, instead of once
# per file. -DROBOSIM_PCH=OFF compiles without (and without the batches below), to check that every
# file includes what it uses.
option(ROBOSIM_PCH "precompile the third-party headers once per target" ON)
# A library's files are also compiled in batches of 8 as one translation unit each (CMake's unity
# build), so the templates they share are instantiated and compiled once per batch; file-local names
# (anonymous namespaces) must then differ between the files of a library.
function(robosim_pch target)
  if(ROBOSIM_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# Model files are found relative to the working directory first, then to the source tree.
add_compile_definitions(ROBOSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The build enforces the layering core -> sim, controllers -> scenarios -> render -> app (report
# stands apart: it reads the runs' files and links none of them): there is
# no project-wide include path; each layer's headers are reachable only through an include root
# of its own (build/include_roots/<layer>/<folder> -> the source folder), which a target gets by
# linking that layer. Including a layer one does not build on fails to compile.
function(robosim_layer target folder)
  string(REPLACE "/" "_" root_name "${folder}")
  set(root ${CMAKE_BINARY_DIR}/include_roots/${root_name})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${root})
endfunction()

# The one list of scenarios (scenarios/catalog.def, which the catalog expands too): the scenario
# sources, the links build/scenarios/<name>, the report's order and the tests' fixtures derive from it.
file(STRINGS ${CMAKE_SOURCE_DIR}/scenarios/catalog.def _catalog_lines REGEX "^ROBOSIM_SCENARIO\\(")
set(ROBOSIM_SCENARIOS "")
foreach(_line ${_catalog_lines})
  string(REGEX REPLACE "^ROBOSIM_SCENARIO\\(([a-z0-9_]+),.*$" "\\1" _name "${_line}")
  list(APPEND ROBOSIM_SCENARIOS ${_name})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/catalog.def)

# The layers up to the renderer are linked into the binaries and into the renderer module
# (render/render_module.h), a shared object: their code is position-independent. (Only theirs: the
# tests' precompiled header must match the executables' flags.)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(controllers)
add_subdirectory(scenarios)
add_subdirectory(render)
set(CMAKE_POSITION_INDEPENDENT_CODE OFF)
add_subdirectory(app)
# The report reads run folders only; it comes after app for the catalog's order of scenarios.
add_subdirectory(report)
add_subdirectory(tools)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
