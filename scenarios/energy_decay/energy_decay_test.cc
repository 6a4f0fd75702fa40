// energy_decay (seed 003 ex. 2a): the kinetic energy from MuJoCo follows T(0) exp(-alpha t) for
// other rates, lengths and starts, and bad rates are refused.
#include <cmath>
#include <vector>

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

// The exercise's robot: three 1 m, 1 kg uniform thin rods. Its kinetic energy at (q, q'), summed rod
// by rod: 1/2 m |v_centre|^2 + 1/2 (m L^2 / 12) w^2, with w the rod's absolute rate.
double thinRodsKineticEnergy(const std::vector<double>& q, const std::vector<double>& qd) {
  const double m = 1, L = 1;
  double T = 0, angle = 0, rate = 0, jx = 0, jy = 0;  // (jx, jy): the velocity of the rod's base
  for (size_t i = 0; i < q.size(); ++i) {
    angle += q[i];
    rate += qd[i];
    const double cx = jx - rate * L / 2 * std::sin(angle), cy = jy + rate * L / 2 * std::cos(angle);
    T += 0.5 * m * (cx * cx + cy * cy) + 0.5 * (m * L * L / 12) * rate * rate;
    jx -= rate * L * std::sin(angle);
    jy += rate * L * std::cos(angle);
  }
  return T;
}

// The MJCF draws 4 cm capsules, its URDF twin no geoms: both are the exercise's thin rods, so a run
// on either is the same run.
TEST(EnergyDecay, TheMjcfAndItsUrdfTwinAreTheExercisesThinRods) {
  const double T0 = thinRodsKineticEnergy({0.3, -0.5, 0.8}, {1, -1, 0.5});  // the defaults
  std::vector<nlohmann::json> runs;
  for (const char* model : {"models/planar3r_vertical.xml", "models/planar3r_vertical.urdf"}) {
    const std::string dir = freshDir(test::testName() + model);
    ASSERT_EQ(run(std::string("--quiet --render none --set model=") + model + " --out " + dir).code, 0) << model;
    runs.push_back(readSummary(dir));
    EXPECT_NEAR(runs.back()["values"]["T0"].get<double>(), T0, 1e-12 * T0) << model;
  }
  EXPECT_NEAR(runs[0]["values"]["T_final"].get<double>(), runs[1]["values"]["T_final"].get<double>(), 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(runs[0]["final"]["q"][i].get<double>(), runs[1]["final"]["q"][i].get<double>(), 1e-12) << i;
  }
}

TEST(EnergyDecay, ANonPositiveRateIsRefused) {
  const test::Result r = run("--quiet --render none --set alpha=0 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("alpha"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::energy_decay_test
