// The same sweep over two MPI ranks on this machine (mpirun -n 2) writes the table the threads do.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "tests/sweep/sweep_csv.h"
#include "tests/support/run_binary.h"

namespace robosim::sweep_mpi_test {
namespace {

// mpirun as root (the CI's user) must be told that is intended.
test::Result onTwoRanks(const std::string& args) {
  return test::runCommand("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 --oversubscribe '" +
                          std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep' " + args);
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

TEST(SweepMpi, BadInputIsRefusedByEveryRankBeforeAnyRun) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = onTwoRanks("mass_pulley_pid --grid KX=1,2 --quiet --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'KX'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace robosim::sweep_mpi_test
