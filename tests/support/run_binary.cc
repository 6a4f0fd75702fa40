#include "tests/support/run_binary.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace robosim::test {

std::string scenarioBinary(const std::string& name) { return std::string(ROBOSIM_BINARY_DIR) + "/scenarios/" + name; }

Result runCommand(const std::string& command) {
  const std::string cmd = "{ " + command + " ; } 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

Result runBinary(const std::string& name, const std::string& args) {
  return runCommand(scenarioBinary(name) + " " + args);
}

std::string freshDir(std::string name) {
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) / ("robosim_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

std::string defaultRun(const std::string& name) {
  namespace fs = std::filesystem;
  const std::string dir = std::string(ROBOSIM_BINARY_DIR) + "/scenario_defaults/" + name;
  std::error_code ec;
  const auto made = fs::last_write_time(dir + "/summary.json", ec);
  if (ec || made < fs::last_write_time(scenarioBinary(name), ec)) {
    runBinary(name, "--quiet --render none --wait --out " + dir);
  }
  return dir;
}

nlohmann::json findCheck(const nlohmann::json& summary, const std::string& name) {
  if (summary.contains("checks")) {
    for (const auto& c : summary["checks"]) {
      if (c.value("name", "") == name) return c;
    }
  }
  return nullptr;
}

nlohmann::json readSummary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  if (!f) return nlohmann::json();
  return nlohmann::json::parse(f);
}

std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names) {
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

std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "_" + info->name();
}

}  // namespace robosim::test
