#!/usr/bin/env bash
# The suite's outside projects (docs/user/own-controller.md), one step per call, as a user would do
# it: against an installed robosim only, with a fresh CMake whose environment is emptied and whose
# projects are copies outside the source tree. Called by ctest's fixtures (tests/CMakeLists.txt):
#   outside_build.sh install   BUILD_DIR OUT_DIR          cmake --install BUILD_DIR --prefix OUT/prefix
#   outside_build.sh plugins   SOURCE_DIR OUT_DIR CXX     the plug-ins of tests/plugins/ -> OUT/plugins
#   outside_build.sh templates OUT_DIR CXX                robosim-new controller + scenario, built, the
#                                                         controller's unit test run
#   outside_build.sh subproject SOURCE_DIR OUT_DIR CXX    a parent project adds robosim with
#                                                         add_subdirectory: it configures, tests off
set -euo pipefail
step="$1"
shift

# A CMake that sees nothing of the caller: only PATH, and the prefix it is given.
fresh_cmake() {
  env -i PATH="$PATH" HOME="$out/home" cmake "$@"
}

case "$step" in
  install)
    build="$1" out="$2"
    rm -rf "$out"
    mkdir -p "$out/home"
    cmake --install "$build" --prefix "$out/prefix" >"$out/install.log"
    echo "installed into $out/prefix"
    ;;
  plugins)
    source_dir="$1" out="$2" cxx="$3"
    rm -rf "$out/src/plugins" "$out/plugins"
    mkdir -p "$out/src" "$out/home"
    cp -r "$source_dir/tests/plugins" "$out/src/plugins"
    fresh_cmake -S "$out/src/plugins" -B "$out/plugins" -DCMAKE_PREFIX_PATH="$out/prefix" \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$out/plugins.configure.log"
    fresh_cmake --build "$out/plugins" -j 2 >"$out/plugins.build.log"
    ls "$out/plugins"/lib*.so
    ;;
  templates)
    out="$1" cxx="$2"
    mkdir -p "$out/src" "$out/home"
    for kind in controller scenario; do
      name="my_$kind"
      [ "$kind" = scenario ] && name=my_exercise
      rm -rf "$out/src/$name" "$out/$name"
      "$out/prefix/bin/robosim-new" "$kind" "$name" "$out/src/$name"
      fresh_cmake -S "$out/src/$name" -B "$out/$name" -DCMAKE_PREFIX_PATH="$out/prefix" \
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$out/$name.configure.log"
      fresh_cmake --build "$out/$name" -j 2 >"$out/$name.build.log"
    done
    # The controller template's own unit test, as its README says.
    env -i PATH="$PATH" ctest --test-dir "$out/my_controller" --output-on-failure
    ;;
  subproject)
    source_dir="$1" out="$2" cxx="$3"
    # robosim's CMake names its own folders only (PROJECT_SOURCE_DIR), never the top project's.
    if grep -rn --include=CMakeLists.txt --include='*.cmake' -E 'CMAKE_(SOURCE|BINARY)_DIR' "$source_dir" \
         --exclude-dir=build --exclude-dir=node_modules --exclude-dir=plugins --exclude-dir=templates; then
      echo "robosim's CMake files above use CMAKE_SOURCE_DIR/CMAKE_BINARY_DIR: wrong as a subproject" >&2
      exit 1
    fi
    rm -rf "$out/src/parent" "$out/parent"
    mkdir -p "$out/src/parent" "$out/home"
    cat >"$out/src/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(parent C CXX)
add_subdirectory("$source_dir" robosim)
add_library(mine MODULE mine.cc)
target_link_libraries(mine PRIVATE robosim::core)
if(ROBOSIM_BUILD_TESTS OR TARGET scenarios_tests)
  message(FATAL_ERROR "robosim's tests are on in a project that did not ask for them")
endif()
foreach(t robosim::core robosim::controllers robosim::sim robosim::scenarios robosim)
  if(NOT TARGET \${t})
    message(FATAL_ERROR "no target \${t}")
  endif()
endforeach()
CMAKE
    cp "$source_dir/tests/plugins/pid.cc" "$out/src/parent/mine.cc"
    fresh_cmake -S "$out/src/parent" -B "$out/parent" -DCMAKE_CXX_COMPILER="$cxx" >"$out/parent.configure.log"
    echo "configured $out/src/parent with robosim as a subproject"
    ;;
  *)
    echo "outside_build.sh: unknown step '$step'" >&2
    exit 2
    ;;
esac
