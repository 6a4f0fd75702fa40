// The same sweep over two MPI ranks on this machine (mpirun -n 2) writes the table the threads do.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "tests/sweep/sweep_csv.h"
#include "tests/support/run_binary.h"

namespace robosim::sweep_mpi_test {
namespace {

// mpirun as root (the CI's user) must be told that is intended.
std::string twoRanks(const std::string& args) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 --oversubscribe '" +
         std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep' " + args;
}
test::Result onTwoRanks(const std::string& args) { return test::runCommand(twoRanks(args)); }

// The process of MPI rank `rank` whose command line names `marker` (its output folder), or -1.
pid_t rankProcess(int rank, const std::string& marker) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmdline(entry.path() / "cmdline"), environ(entry.path() / "environ");
    std::stringstream c, e;
    c << cmdline.rdbuf();
    e << environ.rdbuf();
    std::string env = e.str();
    std::replace(env.begin(), env.end(), '\0', '\n');
    if (c.str().find(marker) == std::string::npos || c.str().find("mpirun") != std::string::npos) continue;
    if (("\n" + env).find("\nOMPI_COMM_WORLD_RANK=" + std::to_string(rank) + "\n") != std::string::npos) return std::stoi(name);
  }
  return -1;
}

TEST(SweepMpi, TwoRanksWriteTheThreadsTable) {
  const std::string ranks = test::freshDir(test::testName() + "_ranks"), threads = test::freshDir(test::testName() + "_threads");
  const std::string args = "mass_pulley_pid --grid KP=20:80:5 --random 'M=uniform(0.5,2)' --samples 2 --seed 11 --duration 2 --quiet";
  const auto a = onTwoRanks(args + " --jobs 1 --out " + ranks);
  ASSERT_EQ(a.code, 0) << a.output;
  const auto b = test::runCommand("'" + std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep' " + args + " --jobs 2 --out " + threads);
  ASSERT_EQ(b.code, 0) << b.output;
  const auto table = test::sweepTableWithoutTiming(ranks + "/sweep.csv");
  EXPECT_EQ(table.size(), 11u) << "a header and 10 rows";
  EXPECT_EQ(table, test::sweepTableWithoutTiming(threads + "/sweep.csv"));
  const auto s = nlohmann::json::parse(std::ifstream(ranks + "/sweep.json"));
  EXPECT_EQ(s["ranks"], 2);
  EXPECT_EQ(s["complete"], true);
}

// A rank killed outright (its machine lost): Open MPI ends the job, and rank 0 — stopped by mpirun's
// SIGTERM — writes every row it gathered and names in sweep.json the runs the dead rank had taken;
// --resume then makes exactly the missing runs, and the table is the uninterrupted sweep's.
TEST(SweepMpi, ARankThatDiesLosesNoRunSilently) {
  const std::string dir = test::freshDir(test::testName()), whole = test::freshDir(test::testName() + "_whole");
  const std::string args = "mass_pulley_pid --grid KP=20:80:150 --duration 1 --quiet";
  const pid_t mpirun = fork();
  if (mpirun == 0) {
    execl("/bin/sh", "sh", "-c", ("exec env " + twoRanks(args + " --jobs 1 --out " + dir) + " >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  // Once rows are coming in, kill rank 1.
  pid_t victim = -1;
  for (int i = 0; i < 400 && victim < 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (std::filesystem::exists(dir + "/sweep.csv")) victim = rankProcess(1, dir);
  }
  ASSERT_GT(victim, 0) << "rank 1 of the sweep was not found";
  kill(victim, SIGKILL);
  int status = 0;
  waitpid(mpirun, &status, 0);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun reports the job failed";

  const auto part = test::sweepTableWithoutTiming(dir + "/sweep.csv");
  ASSERT_GE(part.size(), 2u);
  ASSERT_LT(part.size(), 151u) << "the sweep was cut short";
  std::set<long> present;
  for (size_t r = 1; r < part.size(); ++r) {
    EXPECT_EQ(part[r].size(), part.front().size()) << "whole rows only";
    present.insert(std::stol(part[r][0]));
  }
  const auto s = nlohmann::json::parse(std::ifstream(dir + "/sweep.json"));
  EXPECT_EQ(s["complete"], false);
  EXPECT_EQ(s["runs_done"], static_cast<long>(present.size()));
  ASSERT_TRUE(s.contains("unreturned_runs")) << s.dump();
  for (long i : s["unreturned_runs"].get<std::vector<long>>()) EXPECT_EQ(present.count(i), 0u) << "run " << i;

  const auto resumed = test::runCommand("'" + std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep' " + args + " --resume --out " + dir);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir + "/sweep.json"))["runs_resumed"], static_cast<long>(present.size()));
  ASSERT_EQ(test::runCommand("'" + std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep' " + args + " --jobs 2 --out " + whole).code, 0);
  EXPECT_EQ(test::sweepTableWithoutTiming(dir + "/sweep.csv"), test::sweepTableWithoutTiming(whole + "/sweep.csv"));
}

TEST(SweepMpi, BadInputIsRefusedByEveryRankBeforeAnyRun) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = onTwoRanks("mass_pulley_pid --grid KX=1,2 --quiet --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'KX'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace robosim::sweep_mpi_test
