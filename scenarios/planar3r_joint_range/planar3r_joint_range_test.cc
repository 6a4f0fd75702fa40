// planar3r_joint_range (seed 000 ex. 1): both arm classes converge to (0, ±2π/3, ±2π/3), other
// ranges and steps keep every check, the servo realization is reported as such, and a start off
// the task p = 0 is refused. Expected figures from an independent derivation (closed form
// q1 = q1(0) exp(-alpha t / (12 Delta^2)), checked in docs/derivations/planar3r_joint_range.py).
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::planar3r_joint_range_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("planar3r_joint_range", args); }

TEST(Planar3rJointRange, TheLeftArmClassConvergesToItsOwnConfiguration) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set q0=-2,-2.0943951023931953,-2.0943951023931953 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  EXPECT_EQ(v["arm_class"], "left");
  EXPECT_NEAR(v["q_final"][0].get<double>(), -2 * std::exp(-10 * 400 / (27 * M_PI * M_PI)), 1e-12);
  EXPECT_NEAR(v["q_final"][1].get<double>(), -2 * M_PI / 3, 1e-12);
  EXPECT_NEAR(v["H_final"].get<double>(), 16.0 / 243, 1e-12) << "the same H as the right arm";
  EXPECT_NEAR(v["gradH_final"][1].get<double>(), -8 / (81 * M_PI), 1e-12) << "gradH with the opposite sign";
}

TEST(Planar3rJointRange, DefaultsGiveTheClosedFormLimit) {
  const std::string dir = test::defaultRun("planar3r_joint_range");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["H_bar"].get<double>(), 16.0 / 243, 1e-15);
  EXPECT_NEAR(v["gradH_final"][2].get<double>(), 8 / (81 * M_PI), 1e-12);
  EXPECT_NEAR(v["min_limit_margin"].get<double>(), M_PI / 12, 1e-12);
  EXPECT_LT(v["max_ee_drift"].get<double>(), 1e-12);
}

TEST(Planar3rJointRange, OtherRangesStepsAndTheCorrectionTerm) {
  for (const char* args : {"--set Delta=2.5 --set alpha=20", "--set L=0.7 --set k_task=5", "--set integrator=euler"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
  // Delta = 2.5, alpha = 20: after 10 s q1 is still q1(0) exp(-8/3), not yet at q̄.
  const std::string dir = freshDir(test::testName() + "slow");
  run("--quiet --render none --set Delta=2.5 --set alpha=20 --out " + dir);
  EXPECT_NEAR(readSummary(dir)["values"]["q_final"][0].get<double>(), std::exp(-20 * 10 / (12 * 2.5 * 2.5)), 1e-9);
}

TEST(Planar3rJointRange, ServoRunsReportTheIdealClaimsAsNotApplicable) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set velocity=servo --out " + dir).code, 0);
  int na = 0;
  const auto summary = readSummary(dir);
  for (const auto& c : summary["checks"]) {
    if (c["skipped"].get<bool>()) {
      ++na;
      EXPECT_FALSE(c["required"].get<bool>());
      EXPECT_NE(c["reason"].get<std::string>().find("velocity=servo"), std::string::npos);
    }
  }
  EXPECT_GE(na, 3);
}

TEST(Planar3rJointRange, TheUrdfTwinAsPlant) {
  // The URDF has no capsule geoms: the link length still binds (a thin rod for the inertia).
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--check --quiet --render none --set model=models/planar3r.urdf --set L=0.8 --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(Planar3rJointRange, AStartOffTheTaskIsRefused) {
  const test::Result r = run("--quiet --render none --set q0=1,1,1 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not at the origin the task holds"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::planar3r_joint_range_test
