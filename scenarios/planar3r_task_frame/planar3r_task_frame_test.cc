// planar3r_task_frame (seed 002 ex. 3): the gains from the requirement, q̇(0), the decay for other
// starts and motion times, and bad input. Expected figures from an independent derivation
// (docs/derivations/planar3r_task_frame.py): the printed q̇(0) is right; the default start's error is
// purely normal, so ||e(T/2)||/||e(0)|| = exp(-2 k_n) = 1e-3.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::planar3r_task_frame_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("planar3r_task_frame", args); }

TEST(Planar3rTaskFrame, GainsCommandAndRatioAtTheDefaults) {
  const std::string dir = test::defaultRun("planar3r_task_frame");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["k_t"].get<double>(), 0.5 * std::log(10.0), 1e-15);
  EXPECT_NEAR(v["k_n"].get<double>(), 1.5 * std::log(10.0), 1e-15);
  const double k = 0.5 * std::log(10.0);
  EXPECT_NEAR(v["qd0"][0].get<double>(), 0, 1e-12);
  EXPECT_NEAR(v["qd0"][1].get<double>(), 3 * k, 1e-12);
  EXPECT_NEAR(v["qd0"][2].get<double>(), 6 * k, 1e-12);
  EXPECT_NEAR(v["e0_task"][1].get<double>(), -std::sqrt(40.0), 1e-12);
  EXPECT_NEAR(v["err_ratio_half"].get<double>(), 1e-3, 1e-9);
  EXPECT_LT(v["max_err_matched"].get<double>(), 1e-10);
}

TEST(Planar3rTaskFrame, AnotherStartAndMotionTime) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set q0=0.3,-0.4,1.2 --set T=6 --duration 6 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["e0_task"][0].get<double>(), 0.7114594594782, 1e-11);
  EXPECT_NEAR(v["e0_task"][1].get<double>(), 0.4203421062157, 1e-11);
  EXPECT_NEAR(v["err_ratio_half"].get<double>(), 0.0860976404236, 1e-9);
}

TEST(Planar3rTaskFrame, OtherRequirements) {
  for (const char* args : {"--set reduction=100 --set k_ratio=1", "--set l=1.5 --set Pi=2,1 --set Pf=-1,3", "--dt 0.002"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(Planar3rTaskFrame, BadRequirementsAndUnreachablePathsAreRefused) {
  for (const auto& [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"--set reduction=1", "reduction must be > 1"},
           {"--set k_ratio=0.5", "k_ratio must be >= 1"},
           {"--set Pi=7,0", "out of reach"},
           {"--set Pf=4,2", "zero length"}}) {
    const test::Result r = run("--quiet --render none " + args + " --out " + freshDir(test::testName() + args));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(msg), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace robosim::planar3r_task_frame_test
