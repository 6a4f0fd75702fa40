// The elastic-joint 2R (seed 003 ex. 2c) against the reduced model (3)-(4), and the F/T
// link (seed 003 ex. 1) against the statics of a contact force on its upper face.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scenarios/reference/dh_lagrangian.h"
#include "sim/model_loader.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::elastic_joint_ft_model_test {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

int dof(const mjModel* m, const char* joint) { return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, joint)]; }

TEST(ElasticJoint2R, AccelerationsSatisfyTheReducedModel) {
  auto m = sim::loadModel("models/elastic_joint_2r.xml");
  ASSERT_EQ(m->nv, 4);
  sim::DataPtr d(mj_makeData(m.get()));
  const int iq[2] = {dof(m.get(), "q1"), dof(m.get(), "q2")};
  const int it[2] = {dof(m.get(), "theta1"), dof(m.get(), "theta2")};
  // Link side: two 1 m, 1 kg uniform thin rods (m L^2 / 12 about the centre) in the vertical
  // plane, gravity -y of the base frame.
  std::vector<reference::DhLink> links(2);
  for (auto& l : links) {
    l.row = {0, 1, 0, 0};
    l.mass = 1;
    l.com_i = Vector3d(-0.5, 0, 0);
    l.inertia_i = Vector3d(0, 1.0 / 12, 1.0 / 12).asDiagonal();
  }
  const double K = 100, Mm = 0.05;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), defl(-0.2, 0.2), rate(-2, 2), torque(-20, 20);
  for (int k = 0; k < 100; ++k) {
    mj_resetData(m.get(), d.get());
    Vector2d q, th, qd, thd, tau;
    for (int i = 0; i < 2; ++i) {
      q[i] = angle(rng);
      th[i] = q[i] + defl(rng);
      qd[i] = rate(rng);
      thd[i] = rate(rng);
      tau[i] = torque(rng);
      d->qpos[iq[i]] = q[i];
      d->qpos[it[i]] = th[i];
      d->qvel[iq[i]] = qd[i];
      d->qvel[it[i]] = thd[i];
      d->qfrc_applied[it[i]] = tau[i];
    }
    mj_forward(m.get(), d.get());
    const Vector2d qdd(d->qacc[iq[0]], d->qacc[iq[1]]), thdd(d->qacc[it[0]], d->qacc[it[1]]);
    const auto dyn = reference::dhDynamics(links, q, qd, Vector3d(0, -9.81, 0));
    const Eigen::VectorXd link_residual = dyn.M * qdd + dyn.c + dyn.g + K * (q - th);
    const Eigen::VectorXd motor_residual = Mm * thdd + K * (th - q) - tau;
    EXPECT_LT(link_residual.norm(), 1e-9 * (1 + K));
    EXPECT_LT(motor_residual.norm(), 1e-9 * (1 + tau.norm()));
  }
  // The end effector moves with the links only: planar 2R Jacobian (base frame x-y = world
  // x-z), zero columns for the motors.
  test::PointTerms ee(m.get(), "ee");
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd x(4), xd = Eigen::VectorXd::Zero(4);
    for (int i = 0; i < 4; ++i) x[i] = angle(rng);
    ee.evaluate(x, xd);
    const double a = x[iq[0]], b = x[iq[0]] + x[iq[1]];
    Eigen::Matrix<double, 3, 4> J = Eigen::Matrix<double, 3, 4>::Zero();
    J.col(iq[0]) << -std::sin(a) - std::sin(b), 0, std::cos(a) + std::cos(b);
    J.col(iq[1]) << -std::sin(b), 0, std::cos(b);
    EXPECT_LT((ee.J() - J).norm(), 1e-12);
  }
  // No inertial coupling between links and rotors: M is block diagonal, M_m = 0.05 I.
  Eigen::MatrixXd M(4, 4);
  mj_fullM(m.get(), M.data(), d->qM);
  for (int a : iq)
    for (int b : it) EXPECT_EQ(M(a, b), 0.0);
  EXPECT_NEAR(M(it[0], it[0]), Mm, 1e-15);
  EXPECT_NEAR(M(it[1], it[1]), Mm, 1e-15);
  EXPECT_EQ(M(it[0], it[1]), 0.0);
}

TEST(FtLink, SensorReadsTheContactWrenchAboutTheProximalEnd) {
  auto m = sim::loadModel("models/ft_link.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "link");
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "ft");
  ASSERT_GE(body, 0);
  ASSERT_GE(site, 0);
  const double L = 1, D = 0.2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 100; ++k) {
    // A contact point on the upper face y = D/2 and a force with a component into it.
    const Vector3d p(u(rng) * D / 2, D / 2, (u(rng) + 1) / 2 * L);
    const Vector3d f(3 * u(rng), -std::abs(3 * u(rng)) - 0.1, 3 * u(rng));
    mj_resetData(m.get(), d.get());
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    // xfrc_applied acts at the body's centre of mass: move the force there.
    const Vector3d com(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
    const Vector3d t = (p - com).cross(f);
    for (int i = 0; i < 3; ++i) {
      d->xfrc_applied[6 * body + i] = f[i];
      d->xfrc_applied[6 * body + 3 + i] = t[i];
    }
    mj_forward(m.get(), d.get());
    const Eigen::Map<const Vector3d> force(d->sensordata), torque(d->sensordata + 3);
    // MuJoCo reports the mount's wrench on the link; the exercise's sensor its opposite.
    EXPECT_LT((-force - f).norm(), 1e-9 * (1 + f.norm()));
    EXPECT_LT((-torque - p.cross(f)).norm(), 1e-9 * (1 + f.norm()));
  }
}

}  // namespace
}  // namespace robosim::elastic_joint_ft_model_test
