// mass_pulley_pid (seed 000 ex. 3) beyond the defaults: gains that violate the Routh condition
// are found unstable from the simulated response alone, the run still writes every output, and
// the checks hold for other masses, gains and integrators.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::mass_pulley_pid_test {
namespace {

namespace fs = std::filesystem;
using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("mass_pulley_pid", args); }

TEST(MassPulleyPid, DefaultValues) {
  const std::string dir = test::defaultRun("mass_pulley_pid");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  for (const char* key : {"theta_final", "F_final", "routh_margin", "stable", "poles", "poles_identified"}) {
    EXPECT_TRUE(v.contains(key)) << key;
  }
  EXPECT_TRUE(v["stable"].get<bool>());
  EXPECT_GT(v["routh_margin"].get<double>(), 0);
  // envelope_rate, the simulation's own decay rate, against the dominant real root (-0.6141 1/s,
  // docs/derivations/mass_pulley_pid.py's poles): a check of its own.
  const auto c = test::findCheck(readSummary(dir), "envelope_rate");
  ASSERT_FALSE(c.is_null());
  EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
  EXPECT_NEAR(v["envelope_rate"].get<double>(), -0.6141414689, 1e-6);
}

TEST(MassPulleyPid, UnstableGainsAreDetectedFromTheResponseAndStillWriteEverything) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--check --quiet --render all --width 160 --height 120 --fps 5 --set KP=2 --out " + dir);
  ASSERT_EQ(r.code, 0) << "the simulation agrees with Routh: both say unstable\n" << r.output;
  const auto s = readSummary(dir);
  EXPECT_FALSE(s["values"]["stable"].get<bool>());
  EXPECT_LT(s["values"]["routh_margin"].get<double>(), 0);
  EXPECT_GT(s["values"]["envelope_rate"].get<double>(), 0) << "the error envelope grows";
  const auto c = test::findCheck(s, "envelope_rate");
  ASSERT_FALSE(c.is_null());
  EXPECT_NE(c["reason"].get<std::string>().find("complex pair"), std::string::npos) << "dominant oscillatory mode: n/a";
  for (const char* f : {"summary.json", "log.csv", "final.png", "rollout.mp4", "plots/theta.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
}

class MassPulleyPidVariants : public ::testing::TestWithParam<const char*> {};
TEST_P(MassPulleyPidVariants, ChecksPass) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run(std::string("--check --quiet --render none --out ") + dir + " " + GetParam());
  EXPECT_EQ(r.code, 0) << GetParam() << "\n" << r.output;
}
INSTANTIATE_TEST_SUITE_P(Settings, MassPulleyPidVariants,
                         ::testing::Values("--set KP=5 --duration 600 --dt 0.02", "--set KI=0", "--set KP=20 --set KD=5 --set KI=10",
                                           "--set B=4 --set M=2 --set theta_d=-0.3", "--set g0=1.62",
                                           "--set integrator=euler", "--set timing=sampled --set control_period=0.01",
                                           "--set q0=0.2,0.2 --set qd0=-1,-1"),
                         test::NamedByArgs());

TEST(MassPulleyPid, ADivergingRunStillSaysUnstable) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--quiet --render none --set KP=-60 --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_FALSE(s["values"]["stable"].get<bool>());
  ASSERT_EQ(s["checks"].size(), 1u);
  EXPECT_TRUE(s["checks"][0]["pass"].get<bool>()) << "Routh and the response agree: unstable";
}

TEST(MassPulleyPid, AShortRunDoesNotClaimTheSteadyState) {
  const std::string dir = freshDir(test::testName());
  EXPECT_EQ(run("--check --quiet --render none --duration 2 --out " + dir).code, 1);
  // The summary outlives the loop: iterating a member of a temporary would read freed memory.
  const auto summary = readSummary(dir);
  bool seen = false;
  for (const auto& c : summary["checks"]) {
    if (c["name"] == "theta_to_theta_d") {
      seen = true;
      EXPECT_TRUE(c["skipped"].get<bool>()) << c.dump();
    }
  }
  EXPECT_TRUE(seen);
}

// Too short for the slowest mode to decay by e over the second half: the envelope cannot tell a
// stable loop, so the stability check is skipped with the duration it needs, not failed.
TEST(MassPulleyPid, ARunTooShortToSeeTheSlowestModeDoesNotJudgeStability) {
  const std::string dir = freshDir(test::testName());
  EXPECT_EQ(run("--check --quiet --render none --duration 1 --out " + dir).code, 1);
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "incomplete");
  const auto c = test::findCheck(s, "stable");
  ASSERT_FALSE(c.is_null());
  EXPECT_TRUE(c["skipped"].get<bool>()) << c.dump();
  EXPECT_TRUE(c["required"].get<bool>()) << "the defaults evaluate it";
  EXPECT_NE(c["reason"].get<std::string>().find("(--duration 4)"), std::string::npos) << c.dump();
}

TEST(MassPulleyPid, RefusesAnInconsistentRigidCableStart) {
  const test::Result r = run("--quiet --render none --set q0=0,0.1 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("drop = theta"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::mass_pulley_pid_test
