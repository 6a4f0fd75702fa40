// task_priority_energy (seed 003 ex. 2b): the three torque solutions at the exercise's start against
// an independent derivation (the Lagrangian, KKT solves and RK4 of
// docs/derivations/task_priority_energy.py, not the C++ code), and the checks holding for other gains, rates,
// circles and a single variant.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::task_priority_energy_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("task_priority_energy", args); }

TEST(TaskPriorityEnergy, EachVariantIsCheapestInItsOwnNormAtTheStart) {
  const std::string dir = test::defaultRun("task_priority_energy");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto s = readSummary(dir);
  const auto v = s["values"];
  // Variants in the order (23), (26), (28); cost_Hk[i] = H_k of variant i's torque at t = 0.
  // The derivation's minima: H1 by (26), H2 by (23), H3 by (28).
  EXPECT_NEAR(v["cost_H1"][1].get<double>(), 30.959637370323414, 1e-9);
  EXPECT_NEAR(v["cost_H2"][0].get<double>(), 145.2221457523855, 1e-8);
  EXPECT_NEAR(v["cost_H3"][2].get<double>(), 56.01869164816198, 1e-9);
  for (int k = 1; k <= 3; ++k) {
    const auto c = v["cost_H" + std::to_string(k)];
    const int own = k == 1 ? 1 : k == 2 ? 0 : 2;
    for (int i = 0; i < 3; ++i) {
      if (i != own) {
        EXPECT_GT(c[i].get<double>(), c[own].get<double>() * 1.1) << "H" << k << " of variant " << i;
      }
    }
  }
  EXPECT_LT(v["task_acc_err_max"].get<double>(), 1e-11);
  // e(t) = e'(0) t exp(-10 t) with |e'(0)| = |(0.5778, -0.8680)|: |e(3)| ~ 3e-13.
  for (int i = 0; i < 3; ++i) EXPECT_LT(v["e_final"][i].get<double>(), 2e-12);
  // The derivation's kinetic energies at t = 3 s: (23) 0.12995572089008334, (26) 0.39421736458382794,
  // (28) 0.05449641929040799; the final state is variant (28)'s.
  EXPECT_EQ(s["final"]["trial"].get<int>(), 3);
}

TEST(TaskPriorityEnergy, TorquesAtTheStartAndEnergiesAtTheEndMatchTheDerivation) {
  const std::string dir = test::defaultRun("task_priority_energy");
  ASSERT_TRUE(std::filesystem::exists(dir + "/log.csv"));
  const double tau0[3][3] = {{10.60262614906739, 1.810526422207797, -3.01950059286375},     // (23)
                             {39.21936726267088, 10.53648219638642, -1.5141547110638323},    // (26)
                             {18.57984437633622, 4.242978572359494, -2.599869560840684}};     // (28)
  const std::vector<double> T3 = {0.12995572089008334, 0.39421736458382794, 0.05449641929040799};
  const auto c = test::readCsvColumns(dir + "/log.csv", {"trial", "t", "T", "u_q1", "u_q2", "u_q3"});
  ASSERT_FALSE(c[0].empty());
  std::vector<double> last(3, NAN);
  for (size_t k = 0; k < c[0].size(); ++k) {
    const int trial = static_cast<int>(c[0][k]) - 1;
    last[trial] = c[2][k];
    if (c[1][k] == 0) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(c[3 + j][k], tau0[trial][j], 1e-9) << "variant " << trial << " tau" << j + 1;
    }
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(last[i], T3[i], 1e-8) << "variant " << i;
}

TEST(TaskPriorityEnergy, OtherGainsRatesCirclesAndVariants) {
  for (const char* args : {"--set variant=26", "--set variant=28 --set KP=25 --set KD=4",
                           "--set KP=400 --set KD=50 --set alpha=0.5", "--set R=0.1 --set v=1 --set L=0.8",
                           "--set integrator=euler", "--set qd0=0,0,0 --duration 1",
                           "--set model=models/planar3r_vertical.urdf"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

TEST(TaskPriorityEnergy, AnUnknownVariantIsRefused) {
  const test::Result r = run("--quiet --render none --set variant=24 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("variant"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::task_priority_energy_test
