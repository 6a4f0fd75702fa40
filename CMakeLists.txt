cmake_minimum_required(VERSION 3.22)
project(robosim VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND PROJECT_IS_TOP_LEVEL)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The suite is built when robosim is the top-level project; a project that adds robosim with
# add_subdirectory or FetchContent gets the libraries and binaries only, unless it asks for them.
option(ROBOSIM_BUILD_TESTS "build the test suite (ctest)" ${PROJECT_IS_TOP_LEVEL})
include(GNUInstallDirs)

# Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of a controller plug-in
if(ROBOSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# A sanitizer build: -DROBOSIM_SANITIZE=address,undefined (docs/dev/testing.md). Every target,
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
add_compile_definitions(ROBOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The build enforces the layering core -> sim, controllers -> scenarios -> render -> app (report
# stands apart: it reads the runs' files and links none of them): there is
# no project-wide include path; each layer's headers are reachable only through an include root
# of its own (build/include_roots/<layer>/<folder> -> the source folder), which a target gets by
# linking that layer. Including a layer one does not build on fails to compile.
function(robosim_layer target folder)
  string(REPLACE "/" "_" root_name "${folder}")
  set(root ${PROJECT_BINARY_DIR}/include_roots/${root_name})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
endfunction()

# robosim_library(target): one of robosim's libraries, shared (an outside controller, a plug-in and
# the binaries share one copy of each), versioned with the project (SONAME librobosim_X.so.0.3: before
# 1.0 a minor version may change the interface), installed with its headers (include/robosim/<folder>,
# reached as "<folder>/x.h" as inside the tree) and exported as robosim::<export name>.
function(robosim_library target folder export_name)
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/robosim>)
  add_library(robosim::${export_name} ALIAS ${target})
  install(TARGETS ${target} EXPORT robosimTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development)
  file(GLOB headers ${PROJECT_SOURCE_DIR}/${folder}/*.h ${PROJECT_SOURCE_DIR}/${folder}/*.def)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robosim/${folder} COMPONENT development)
endfunction()

# The one list of scenarios (scenarios/catalog.def, which the catalog expands too): the scenario
# sources, the links build/scenarios/<name>, the report's order and the tests' fixtures derive from it.
file(STRINGS ${PROJECT_SOURCE_DIR}/scenarios/catalog.def _catalog_lines REGEX "^ROBOSIM_SCENARIO\\(")
set(ROBOSIM_SCENARIOS "")
foreach(_line ${_catalog_lines})
  string(REGEX REPLACE "^ROBOSIM_SCENARIO\\(([a-z0-9_]+),.*$" "\\1" _name "${_line}")
  list(APPEND ROBOSIM_SCENARIOS ${_name})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/catalog.def)

# Installed binaries and libraries find robosim's libraries beside them (bin/../lib): a prefix can be
# moved as a whole.
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(controllers)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(app)
# The report reads run folders only; it comes after app for the catalog's order of scenarios.
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(python)
add_subdirectory(tools)
add_subdirectory(bench)

# The installed package (docs/user/own-controller.md): the libraries and headers above, the models
# (share/robosim/models: installed binaries load these, not the source tree's), the templates of
# robosim-new, and the CMake package an outside project finds with find_package(robosim 0.3).
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosim/models COMPONENT runtime
        PATTERN "pictures" EXCLUDE PATTERN "README.md" EXCLUDE)
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosim/templates COMPONENT development)
include(CMakePackageConfigHelpers)
set(ROBOSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/robosim)
install(EXPORT robosimTargets NAMESPACE robosim:: DESTINATION ${ROBOSIM_CMAKE_DIR} COMPONENT development)
configure_package_config_file(cmake/robosimConfig.cmake.in ${PROJECT_BINARY_DIR}/robosimConfig.cmake
                              INSTALL_DESTINATION ${ROBOSIM_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
# 0.3 accepts 0.3.x only: before 1.0 a minor version may change the plug-in interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/robosimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/robosimConfig.cmake ${PROJECT_BINARY_DIR}/robosimConfigVersion.cmake
        DESTINATION ${ROBOSIM_CMAKE_DIR} COMPONENT development)

if(ROBOSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
