// ft_contact (seed 003 ex. 1): the wrench and the recovered contact point against an independent
// derivation (a helper's hand computation in docs/derivations/ft_contact.py, not the C++ code), for the
// exercise's contact and for contacts on other faces, with noise against the first-order
// prediction, and bad contacts refused.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::ft_contact_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("ft_contact", args); }

TEST(FtContact, TheExercisesContactIsRecovered) {
  const std::string dir = test::defaultRun("ft_contact");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto s = readSummary(dir);
  const auto v = s["values"];
  const double f[3] = {1, 2, 1}, mu[3] = {-1.1, 0.55, 0}, r[3] = {-11.0 / 120, -11.0 / 60, 11.0 / 24};
  const double p[3] = {0.05, 0.1, 0.6};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(v["f_s"][i].get<double>(), f[i], 1e-12);
    EXPECT_NEAR(v["mu_s"][i].get<double>(), mu[i], 1e-12);
    EXPECT_NEAR(v["r_min"][i].get<double>(), r[i], 1e-12);
    EXPECT_NEAR(v["p_c_est"][i].get<double>(), p[i], 1e-12);
  }
  EXPECT_NEAR(v["r_min_norm"].get<double>(), 0.502079011046402, 1e-12);
  EXPECT_NEAR(v["lambda_c"].get<double>(), 17.0 / 120, 1e-12);
  EXPECT_LT(v["p_c_err"].get<double>(), 1e-12);
  // The weight the tare removes: 2 kg x 9.81 along -z.
  EXPECT_NEAR(v["tare_force"][2].get<double>(), -19.62, 1e-9);
  // The exercise's force pulls on the upper face: said in a note.
  ASSERT_EQ(s["notes"].size(), 1u);
  EXPECT_NE(s["notes"][0].get<std::string>().find("pulls"), std::string::npos);
}

TEST(FtContact, OtherFacesForcesAndPoints) {
  struct Case {
    const char* args;
    double p[3];
  };
  const Case cases[] = {
      {"--set contact_force=0,0,-5 --set contact_point=0.02,-0.03,1.0 --set face=+z", {0.02, -0.03, 1.0}},
      {"--set contact_force=-3,0.5,0.2 --set contact_point=0.1,0.05,0.3 --set face=auto", {0.1, 0.05, 0.3}},
      {"--set contact_force=0,1,0 --set contact_point=0.04,-0.1,0.75 --set face=-y", {0.04, -0.1, 0.75}},
      {"--set contact_force=0,1,0 --set contact_point=0.04,-0.1,0.75 --set face=auto --set g0=0", {0.04, -0.1, 0.75}},
  };
  for (const Case& c : cases) {
    const std::string dir = freshDir(test::testName() + c.args);
    const test::Result r = run(std::string("--check --quiet --render none ") + c.args + " --out " + dir);
    ASSERT_EQ(r.code, 0) << c.args << "\n" << r.output;
    const auto v = readSummary(dir)["values"];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v["p_c_est"][i].get<double>(), c.p[i], 1e-12) << c.args;
  }
}

TEST(FtContact, APushRuleOnThePullingForceFindsTheLowerFace) {
  // The line of action enters the link at y = -D/2, (-0.05, -0.1, 0.5): 0.2449 m from the true point.
  const std::string dir = freshDir(test::testName());
  EXPECT_EQ(run("--check --quiet --render none --set face=auto --out " + dir).code, 1);
  const auto v = readSummary(dir)["values"];
  EXPECT_EQ(v["face"], "-y");
  EXPECT_NEAR(v["p_c_err"].get<double>(), 0.244948974278318, 1e-12);
}

TEST(FtContact, NoiseMatchesTheFirstOrderPrediction) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set noise=0.01 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  // The derivation's linearization: RMS error 0.719205773367014 sigma.
  EXPECT_NEAR(v["p_c_spread_rms_predicted"].get<double>(), 0.00719205773367014, 1e-8);
  EXPECT_NEAR(v["p_c_spread_rms"].get<double>(), 0.00719205773367014, 0.0007);
  // The headline values are the measurement's: the mean wrench, off by the noise left after averaging.
  EXPECT_GT(v["p_c_err"].get<double>(), 1e-6);
  EXPECT_LT(v["p_c_err"].get<double>(), 0.002);
}

TEST(FtContact, TheTaresNoiseDoesNotSpoilTheSpreadCheck) {
  for (const char* seed : {"2", "3", "4", "5", "6", "7"}) {
    const std::string args = std::string("--set noise=0.01 --set tare_samples=1 --set seed=") + seed;
    const test::Result r = run("--check --quiet --render none " + args + " --out " + freshDir(test::testName() + seed));
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(FtContact, SettingsOfAClosedLoopAreRefusedNotIgnored) {
  // No controller and no integration: an integrator, a timing or a controller model would change nothing.
  for (const std::string set : {"integrator=euler", "timing=sampled", "controller_model=models/ft_link.xml"}) {
    const std::string dir = freshDir(test::testName() + set.substr(0, set.find('=')));
    const test::Result r = run("--quiet --render none --set " + set + " --out " + dir);
    EXPECT_EQ(r.code, 2) << set << ": " << r.output;
    EXPECT_NE(r.output.find("does not apply to ft_contact"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir));
  }
}

TEST(FtContact, ATangentForceCannotBeLocatedAndSaysSo) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set contact_force=1,0,1 --out " + dir).code, 0);
  const auto s = readSummary(dir);
  bool said = false;
  for (const auto& n : s["notes"]) said = said || n.get<std::string>().find("tangent") != std::string::npos;
  EXPECT_TRUE(said) << s["notes"];
}

TEST(FtContact, BadContactsAreRefused) {
  for (const char* args : {"--set contact_point=0.05,0.2,0.6", "--set contact_point=0,0,0.5",
                           "--set contact_force=0,0,0", "--set contact_force=1,2", "--set noise=-1",
                           "--set tare_samples=0.5", "--set seed=1.5", "--set contact_point=0,0,0.5",
                           "--set contact_force=1e160,2e160,1e160", "--set contact_force=1e-12,0,0"}) {
    const test::Result r = run(std::string("--quiet --render none ") + args + " --out " + freshDir(test::testName() + args));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  }
}

// A valid run whose plots have nothing finite to show is still a valid run, and one whose every
// estimate is undefined says so with a failed check instead of an ok of nulls.
TEST(FtContact, UndefinedEstimatesAreDrawnAndSaid) {
  const std::string tangent = freshDir(test::testName() + "_tangent");
  const test::Result t = run("--quiet --render png --width 160 --height 120 --set contact_force=1,0,0 --out " + tangent);
  EXPECT_EQ(t.code, 0) << t.output;
  EXPECT_EQ(readSummary(tangent)["status"], "ok");
  EXPECT_TRUE(std::filesystem::exists(tangent + "/plots/p_c_estimates.png"));
  const std::string swamped = freshDir(test::testName() + "_noise");
  const test::Result n = run("--quiet --render none --set noise=1e300 --out " + swamped);
  EXPECT_EQ(n.code, 0) << "without --check: " << n.output;
  const auto s = readSummary(swamped);
  EXPECT_EQ(s["status"], "checks_failed");
  const auto c = test::findCheck(s, "noisy_estimate_defined");
  ASSERT_FALSE(c.is_null()) << s.dump(1);
  EXPECT_FALSE(c["pass"].get<bool>());
}

}  // namespace
}  // namespace robosim::ft_contact_test
