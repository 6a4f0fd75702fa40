// Running a scenario's command line inside the test process (app::runScenarioCli), for inputs that
// are refused before anything is simulated: the same code path as the binary, without paying for
// a process and its libraries' start per case.
#pragma once

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "tests/support/run_binary.h"

namespace robosim::test {

// `args` split at spaces (no quoting: the cases have none); stdout and stderr together.
inline Result runInProcess(const std::string& scenario, const std::string& args) {
  std::vector<std::string> words = {scenario};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::ostringstream captured;
  std::streambuf* const out = std::cout.rdbuf(captured.rdbuf());
  std::streambuf* const err = std::cerr.rdbuf(captured.rdbuf());
  int code = -1;
  try {
    code = app::runScenarioCli(scenario, static_cast<int>(words.size()), argv.data());
  } catch (...) {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
    throw;
  }
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  return {code, captured.str()};
}

}  // namespace robosim::test
