// Running a scenario binary as a user would, for the scenario tests (tests/support/run_binary.cc,
// compiled once into robosim_test_support).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace robosim::test {

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

// The path of a scenario binary (build/scenarios/<name>).
std::string scenarioBinary(const std::string& name);

// Runs a shell command line (sh -c), stdout and stderr together.
Result runCommand(const std::string& command);

// build/scenarios/<name> with `args` (as a shell would split them).
Result runBinary(const std::string& name, const std::string& args);

// An empty (nonexistent) folder under the test temp dir.
std::string freshDir(std::string name);

// The folder of a scenario's default run (--quiet --render none, the defaults of every parameter),
// made once per suite: ctest's fixture tests scenario_defaults/<name> (tests/CMakeLists.txt) run
// each binary into build/scenario_defaults/<name>/ before any test that reads it. A test binary run
// by hand makes it itself when it is missing or older than the scenario binary.
std::string defaultRun(const std::string& name);

// The check `name` of a summary.json, or null when the summary has none of that name (a test then
// asserts it exists before it looks at it: a loop over the checks alone would pass without it).
nlohmann::json findCheck(const nlohmann::json& summary, const std::string& name);

// <dir>/summary.json, or a null json when it is missing.
nlohmann::json readSummary(const std::string& dir);

// Columns of a log.csv by name, as numbers (empty vectors if the file or a column is missing).
std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names);

// "<suite>_<test>" of the running test: a name for its own folder.
std::string testName();

}  // namespace robosim::test
