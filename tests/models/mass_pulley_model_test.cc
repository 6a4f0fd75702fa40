// Mass-pulley models of seed 000 ex. 3: MuJoCo's accelerations at random states and
// inputs against the equations of motion of the exercise.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "sim/model_params.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::mass_pulley_model_test {
namespace {

constexpr double kG0 = 9.81;

int dof(const mjModel* m, const char* joint) { return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, joint)]; }

// Rigid cable: (B + M) theta'' - M g0 = F. The cable is a stiff soft constraint in
// MuJoCo: impedance d = 0.9999 leaves (1 - d) of the gap between the two masses'
// unconstrained accelerations (|F|/B + g0) as error; stated tolerance twice that.
TEST(MassPulleyRigid, AccelerationSatisfiesTheModel) {
  auto m = sim::loadModel("models/mass_pulley_rigid.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  const int th = dof(m.get(), "theta"), dr = dof(m.get(), "drop");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> pos(-0.5, 0.5), vel(-1, 1), force(-40, 40), mass(0.5, 5);
  for (int k = 0; k < 100; ++k) {
    const double B = mass(rng), M = mass(rng);
    sim::setBodyMass(m.get(), "B", B);
    sim::setBodyMass(m.get(), "M", M);
    sim::finalizeParams(m.get());  // the constraint's regularization scales with the masses
    mj_resetData(m.get(), d.get());
    d->qpos[th] = d->qpos[dr] = pos(rng);  // on the constraint manifold
    d->qvel[th] = d->qvel[dr] = vel(rng);
    const double F = force(rng);
    d->qfrc_applied[th] = F;
    mj_forward(m.get(), d.get());
    const double expected = (F + M * kG0) / (B + M);
    const double tol = 2e-4 * (std::abs(F) / B + kG0);
    EXPECT_NEAR(d->qacc[th], expected, tol) << "B=" << B << " M=" << M << " F=" << F;
    EXPECT_NEAR(d->qacc[dr], d->qacc[th], tol);
  }
}

TEST(MassPulleyRigid, ConstantForceGivesUniformAcceleration) {
  auto m = sim::loadModel("models/mass_pulley_rigid.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  const int th = dof(m.get(), "theta");
  d->qfrc_applied[th] = -4;  // with B = 2, M = 1: theta'' = (-4 + 9.81) / 3
  for (int k = 0; k < 1000; ++k) mj_step(m.get(), d.get());
  const double a = (-4 + kG0) / 3;
  EXPECT_NEAR(d->qpos[th], 0.5 * a * 1.0, 1e-3 * 0.5 * a);
  EXPECT_NEAR(d->qpos[dof(m.get(), "drop")], d->qpos[th], 1e-4);
}

TEST(MassPulleyElastic, AccelerationsSatisfyTheTwoEquations) {
  auto m = sim::loadModel("models/mass_pulley_elastic.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  const int th = dof(m.get(), "theta"), q = dof(m.get(), "q");
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), vel(-1, 1), force(-40, 40), mass(0.5, 5), stiff(10, 1000);
  for (int k = 0; k < 100; ++k) {
    const double B = mass(rng), M = mass(rng), K = stiff(rng);
    sim::setBodyMass(m.get(), "B", B);
    sim::setBodyMass(m.get(), "M", M);
    sim::setTendonStiffness(m.get(), "stretch", K);
    sim::finalizeParams(m.get());
    mj_resetData(m.get(), d.get());
    d->qpos[th] = pos(rng);
    d->qpos[q] = pos(rng);
    d->qvel[th] = vel(rng);
    d->qvel[q] = vel(rng);
    const double F = force(rng);
    d->qfrc_applied[th] = F;
    mj_forward(m.get(), d.get());
    const double stretch = d->qpos[th] - d->qpos[q];
    // B theta'' + K (theta - q) = F;  M q'' + K (q - theta) - M g0 = 0.
    EXPECT_NEAR(B * d->qacc[th] + K * stretch, F, 1e-9 * (1 + std::abs(F)));
    EXPECT_NEAR(M * d->qacc[q] - K * stretch - M * kG0, 0.0, 1e-9 * (1 + M * kG0));
  }
  EXPECT_THROW(sim::setTendonStiffness(m.get(), "nope", 1), sim::ModelError);
}

}  // namespace
}  // namespace robosim::mass_pulley_model_test
