// elastic_joint_energy (seed 003 ex. 2c): T_tot(0) and tau(0) against an independent derivation (a
// helper's Lagrangian in docs/derivations/elastic_joint_energy.py, not the C++ code), the decay exp(-beta t) wherever the exact
// factor is in use for other rates, stiffnesses, starts and integrators, and bad input refused.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::elastic_joint_energy_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("elastic_joint_energy", args); }

TEST(ElasticJointEnergy, TheDefaultsDecayUntilTheMotorsAlmostStop) {
  const std::string dir = test::defaultRun("elastic_joint_energy");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  // T_tot(0) = 1/2 qd^T M(q) qd + 1/2 thetad^T Mm thetad at q = (0.3, -0.5), qd = (1, -1), thetad = (2, -2).
  EXPECT_NEAR(v["Ttot0"].get<double>(), 0.8666666666666669, 1e-12);
  EXPECT_LT(v["max_rel_dev"].get<double>(), 1e-5);
  // The exact factor holds until the motor speed first drops below dls_speed = 1 rad/s (t ~ 0.07 s);
  // from then on the damped factor holds the motors near rest most of the time.
  EXPECT_GT(v["dls_first_t"].get<double>(), 0.03);
  EXPECT_LT(v["dls_first_t"].get<double>(), 0.2);
  EXPECT_GT(v["dls_active_fraction"].get<double>(), 0.5);
  // The derivation's tau(0) from eq. (33).
  EXPECT_NEAR(v["tau0"][0].get<double>(), 12.864444109370826, 1e-9);
  EXPECT_NEAR(v["tau0"][1].get<double>(), 7.135555890629177, 1e-9);
}

TEST(ElasticJointEnergy, OtherRatesStiffnessesStartsAndIntegrators) {
  // A stiffer spring needs a finer step (the damped region's rate grows with the links' share S).
  for (const char* args : {"--set beta=1 --set K=400 --dt 0.0002", "--set beta=5 --set K=50", "--set Mm=0.2 --set qd0=0,0,3,1",
                           "--set integrator=euler --duration 1 --dt 0.0001", "--set mu=2 --set dls_speed=2",
                           "--set dls_speed=0 --duration 0.05"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(ElasticJointEnergy, ACoarseRunFailsTheDecayCheck) {
  // Euler at 1 ms misses the decay by 7 %, RK4 at 10 ms by 33 %: both above the 5 % cap of the
  // discretization allowance, so no rerun at dt/2, dt/4 can excuse them.
  for (const char* args : {"--set integrator=euler --duration 1", "--dt 0.01"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.output;
  }
}

TEST(ElasticJointEnergy, AMotorStartBelowTheDampedSpeedHasNoDecayToCheck) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--quiet --render none --set qd0=1,-1,0,0 --out " + dir).code, 0);
  const auto summary = readSummary(dir);  // kept: a range-for over a temporary's member would dangle
  const auto c = test::findCheck(summary, "max_rel_dev");
  ASSERT_FALSE(c.is_null()) << "no check max_rel_dev";
  EXPECT_TRUE(c["skipped"].get<bool>()) << c.dump();
}

TEST(ElasticJointEnergy, WithoutTheDampedFactorTheLoopFailsAtZeroMotorSpeed) {
  // mu tiny: the factor theta'/(|theta'|^2 + mu^2) makes the loop stiff (rates S / (Mm mu^2)) and
  // an explicit step of 1 ms cannot follow it: a simulation failure, not a wrong answer.
  const test::Result r = run("--quiet --render none --set mu=1e-3 --set dls_speed=0.05 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 3) << r.output;
}

TEST(ElasticJointEnergy, BadParametersAreRefused) {
  for (const char* args : {"--set beta=0", "--set mu=-1", "--set dls_speed=-0.1", "--set K=0"}) {
    const test::Result r = run(std::string("--quiet --render none ") + args + " --out " + freshDir(test::testName() + args));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace robosim::elastic_joint_energy_test
