// What the outside tests share: the installed robosim and the outside builds of the fixtures
// (tests/outside/outside_build.sh), under build/outside/.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/support/run_binary.h"

namespace robosim::outside_test {

inline std::string outsideDir() { return ROBOSIM_OUTSIDE_DIR; }
inline std::string installedRobosim() { return outsideDir() + "/prefix/bin/robosim"; }
inline std::string plugin(const std::string& name) { return outsideDir() + "/plugins/lib" + name + ".so"; }
// The controller template's plug-in (robosim-new controller my_controller).
inline std::string templatePlugin() { return outsideDir() + "/my_controller/libmy_controller.so"; }

// The installed robosim with `args`, started in a folder of its own (not the source tree, whose
// models/ a relative model path would otherwise find first).
inline test::Result runInstalled(const std::string& args) {
  const std::string work = outsideDir() + "/work";
  std::filesystem::create_directories(work);
  return test::runCommand("cd '" + work + "' && '" + installedRobosim() + "' " + args);
}

// sha256sum's digest of a file.
inline std::string sha256(const std::string& file) {
  const auto r = test::runCommand("sha256sum '" + file + "'");
  return r.output.substr(0, 64);
}

}  // namespace robosim::outside_test
