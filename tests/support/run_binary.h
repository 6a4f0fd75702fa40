// Running a scenario binary as a user would, for the scenario tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace robosim::test {

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

inline std::string scenarioBinary(const std::string& name) { return std::string(ROBOSIM_BINARY_DIR) + "/scenarios/" + name; }

inline Result runBinary(const std::string& name, const std::string& args) {
  const std::string cmd = scenarioBinary(name) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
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

inline nlohmann::json readSummary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  if (!f) return nlohmann::json();
  return nlohmann::json::parse(f);
}

inline std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "_" + info->name();
}

}  // namespace robosim::test
