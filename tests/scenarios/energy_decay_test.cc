// energy_decay (seed 003 ex. 2a): the kinetic energy from MuJoCo follows T(0) exp(-alpha t) for
// other rates, lengths and starts, and bad rates are refused.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::energy_decay_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("energy_decay", args); }

TEST(EnergyDecay, TheDefaultsDecayAtAlpha) {
  const std::string dir = test::defaultRun("energy_decay");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["T_final"].get<double>() / v["T0"].get<double>(), std::exp(-2.0 * 3), 1e-10);
  EXPECT_LT(v["max_rel_dev"].get<double>(), 1e-9);
}

TEST(EnergyDecay, OtherRatesLengthsStartsAndIntegrators) {
  for (const char* args : {"--set alpha=0.5 --set L=0.7 --set qd0=3,2,-1", "--set alpha=10 --duration 1",
                           "--set integrator=euler", "--set q0=1,1,1 --set qd0=0,0,2"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(EnergyDecay, ANonPositiveRateIsRefused) {
  const test::Result r = run("--quiet --render none --set alpha=0 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("alpha"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::energy_decay_test
