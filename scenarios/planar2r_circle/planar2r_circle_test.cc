// planar2r_circle (seed 004 ex. 3): both inverse kinematics solutions and their feed-forward
// velocities, q̇(0) from q_off with the rotating-frame law, the decay for other speeds, radii and
// time constants, and bad input. Expected figures from an independent derivation
// (docs/derivations/planar2r_circle.py); the printed (22) and (23) differ (docs/seed-errata.md).
#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::planar2r_circle_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("planar2r_circle", args); }

TEST(Planar2rCircle, InverseKinematicsAndFeedForwardAtTheDefaults) {
  const std::string dir = test::defaultRun("planar2r_circle");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["q0_up"][0].get<double>(), 1.8003265095, 1e-9);
  EXPECT_NEAR(v["q0_up"][1].get<double>(), -2.1834004748, 1e-9);
  EXPECT_NEAR(v["qd0_up"][0].get<double>(), -2.741100077721, 1e-9);
  EXPECT_NEAR(v["qd0_up"][1].get<double>(), -4.400152785735, 1e-9);
  EXPECT_NEAR(v["qd0_down"][0].get<double>(), -7.141252863456, 1e-9);
  EXPECT_NEAR(v["qd0_down"][1].get<double>(), 4.400152785735, 1e-9);
  EXPECT_NEAR(v["qd0"][0].get<double>(), -72.17691453624, 1e-8);
  EXPECT_NEAR(v["qd0"][1].get<double>(), 122.8179306876, 1e-8);
}

TEST(Planar2rCircle, OtherSpeedRadiusAndTimeConstants) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set v=1 --set R=0.1 --set tau_x=0.2 --set tau_y=0.1 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["qd0"][0].get<double>(), -37.82050807569, 1e-8);
  EXPECT_NEAR(v["qd0"][1].get<double>(), 65.14101615138, 1e-8);
  for (const char* args : {"--set C0=0.3,-0.2 --set L1=0.6", "--set tau_x=0.02 --set tau_y=0.2 --set integrator=euler --dt 0.00005"}) {
    const std::string d = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + d);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(Planar2rCircle, CirclesOutOfReachAreRefused) {
  for (const char* args : {"--set C0=0.9,0.3", "--set C0=0,0 --set R=0.05 --set L2=0.3"}) {
    const test::Result r = run(std::string("--quiet --render none ") + args + " --out " + freshDir(test::testName() + args));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("reach"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace robosim::planar2r_circle_test
