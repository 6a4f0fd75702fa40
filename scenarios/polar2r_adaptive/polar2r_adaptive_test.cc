// polar2r_adaptive (seed 003 ex. 3): the payload lives in the plant only, the estimates converge
// under the default excitation and need not under a single sinusoid, while tracking converges
// and V never increases in both.
#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::polar2r_adaptive_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("polar2r_adaptive", args); }

TEST(Polar2rAdaptive, EstimatesConvergeToTheTrueCoefficients) {
  const std::string dir = test::defaultRun("polar2r_adaptive");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto s = readSummary(dir);
  EXPECT_EQ(s["params"]["controller_model"], "models/polar2r.xml") << "the known part has no payload";
  const auto v = s["values"];
  for (const char* key : {"e_final", "rho_true", "rho_hat_final", "pi_hat_final", "lyapunov_max_increase"}) {
    EXPECT_TRUE(v.contains(key)) << key;
  }
  EXPECT_LE(v["lyapunov_max_increase"].get<double>(), 1e-8);
}

TEST(Polar2rAdaptive, ASingleSinusoidTracksButNeedNotIdentify) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set excitation=single --out " + dir).code, 0);
  const auto s = readSummary(dir);
  const auto rho = test::findCheck(s, "rho_converges"), tracking = test::findCheck(s, "tracking_converges");
  ASSERT_FALSE(rho.is_null()) << "no check rho_converges";
  ASSERT_FALSE(tracking.is_null()) << "no check tracking_converges";
  EXPECT_TRUE(rho["skipped"].get<bool>());
  EXPECT_FALSE(rho["required"].get<bool>());
  EXPECT_TRUE(tracking["pass"].get<bool>());
}

TEST(Polar2rAdaptive, OtherPayloadsAndGains) {
  for (const char* args : {"--set m_p=0.5 --set I_p=0.002,0.003,0.004", "--set KP=50,80 --set KD=10,15"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(Polar2rAdaptive, ThePlantOnlyPayloadDoesNotReachTheControllerModel) {
  // The payload model (2 kg built in) as controller model and m_p = 3 kg: the binding is
  // plant-only, so the known part keeps 2 kg and the estimate of m_p converges to the 1 kg it lacks.
  const std::string dir = freshDir(test::testName());
  run("--quiet --render none --set controller_model=models/polar2r_payload.xml --set m_p=3 --out " + dir);
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["rho_hat_final"][3].get<double>(), 1.0, 0.01) << v.dump();
  EXPECT_NEAR(v["rho_true"][3].get<double>(), 3.0, 1e-12);
}

}  // namespace
}  // namespace robosim::polar2r_adaptive_test
