// Running a scenario binary as a user would, for the scenario tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace robosim::test {

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

inline std::string scenarioBinary(const std::string& name) { return std::string(ROBOSIM_BINARY_DIR) + "/scenarios/" + name; }

// Runs a shell command line (sh -c), stdout and stderr together.
inline Result runCommand(const std::string& command) {
  const std::string cmd = "{ " + command + " ; } 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result runBinary(const std::string& name, const std::string& args) {
  return runCommand(scenarioBinary(name) + " " + args);
}

// An empty (nonexistent) folder under the test temp dir.
inline std::string freshDir(std::string name) {
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) / ("robosim_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

// The folder of a scenario's default run (--quiet --render none, the defaults of every parameter),
// made once per suite: ctest's fixture tests scenario_defaults/<name> (tests/CMakeLists.txt) run
// each binary into build/scenario_defaults/<name>/ before any test that reads it. A test binary run
// by hand makes it itself when it is missing or older than the scenario binary.
inline std::string defaultRun(const std::string& name) {
  namespace fs = std::filesystem;
  const std::string dir = std::string(ROBOSIM_BINARY_DIR) + "/scenario_defaults/" + name;
  std::error_code ec;
  const auto made = fs::last_write_time(dir + "/summary.json", ec);
  if (ec || made < fs::last_write_time(scenarioBinary(name), ec)) {
    runBinary(name, "--quiet --render none --wait --out " + dir);
  }
  return dir;
}

inline nlohmann::json readSummary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  if (!f) return nlohmann::json();
  return nlohmann::json::parse(f);
}

// Columns of a log.csv by name, as numbers (empty vectors if the file or a column is missing).
inline std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names) {
  std::vector<std::vector<double>> out(names.size());
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line)) return out;
  std::vector<int> index(names.size(), -1);
  std::stringstream header(line);
  std::string cell;
  for (int c = 0; std::getline(header, cell, ','); ++c) {
    for (size_t k = 0; k < names.size(); ++k) {
      if (cell == names[k]) index[k] = c;
    }
  }
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    for (size_t k = 0; k < names.size(); ++k) {
      if (index[k] >= 0 && index[k] < static_cast<int>(row.size())) out[k].push_back(row[index[k]]);
    }
  }
  return out;
}

inline std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "_" + info->name();
}

}  // namespace robosim::test
