// Spatial 4R (seed 004 ex. 1): MuJoCo's M, bias and TCP pose/Jacobian, for the MJCF and
// its URDF twin, against the DH table of the exercise and the DH Lagrangian reference
// (scenarios/reference/dh_lagrangian.h), which is itself checked against the polar 2R
// closed form here.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "scenarios/reference/dh_lagrangian.h"
#include "scenarios/reference/polar2r.h"
#include "sim/model_loader.h"
#include "tests/support/compare.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::spatial4r_model_test {
namespace {

using reference::DhLink;
using reference::DhRow;
using Eigen::Vector3d;
using Eigen::VectorXd;

using test::relErr;

// The models give each link's inertial data in its body frame B_i (DH frame i-1 rotated
// by q_i); DH frame i = B_i Trans_z(d) Trans_x(a) Rot_x(alpha).
DhLink fromBody(const DhRow& row, double mass, const Vector3d& com_B, const Vector3d& I_B) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(row.alpha, Vector3d::UnitX()).toRotationMatrix();
  DhLink l;
  l.row = row;
  l.mass = mass;
  l.com_i = R.transpose() * (com_B - Vector3d(row.a, 0, row.d));
  l.inertia_i = R.transpose() * I_B.asDiagonal() * R;
  return l;
}

std::vector<DhLink> spatial4r() {
  const double d1 = 0.333, a2 = 0.45, a3 = 0.1, d4 = 0.5;
  return {fromBody({-M_PI / 2, 0, d1, 0}, 4.0, {0, 0, d1 / 2}, {0.04, 0.04, 0.01}),
          fromBody({0, a2, 0, 0}, 3.0, {a2 / 2, 0, 0}, {0.005, 0.06, 0.06}),
          fromBody({-M_PI / 2, a3, 0, 0}, 2.0, {a3 / 2, 0, 0}, {0.004, 0.004, 0.004}),
          fromBody({0, 0, d4, 0}, 1.5, {0, 0, d4 / 2}, {0.03, 0.03, 0.003})};
}

TEST(DhLagrangian, ReproducesThePolar2RClosedForm) {
  reference::polar2r::Params p;
  p.mp = 2;
  p.Ipx = 0.01;
  p.Ipy = 0.02;
  p.Ipz = 0.03;
  // Link 1's mass lies on axis 1; link 2 and the payload lumped in DH frame 2.
  DhLink l1 = fromBody({M_PI / 2, 0, p.d1, 0}, 2.0, {0, 0, 0.25}, {0.0429, 0.0429, p.I1z});
  const double m2 = p.m2 + p.mp;
  const Vector3d com2((p.m2 * (-p.a2 / 2)) / m2, 0, 0);
  Eigen::Matrix3d I2 = Vector3d(p.I2x + p.Ipx, p.I2y + p.Ipy, p.I2z + p.Ipz).asDiagonal();
  // Parallel-axis shifts of both parts to the lumped centre of mass (along x2).
  I2(1, 1) += p.m2 * std::pow(-p.a2 / 2 - com2.x(), 2) + p.mp * std::pow(com2.x(), 2);
  I2(2, 2) += p.m2 * std::pow(-p.a2 / 2 - com2.x(), 2) + p.mp * std::pow(com2.x(), 2);
  DhLink l2;
  l2.row = {0, p.a2, 0, 0};
  l2.mass = m2;
  l2.com_i = com2;
  l2.inertia_i = I2;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng)), qd(u(rng), u(rng));
    const auto dyn = reference::dhDynamics({l1, l2}, q, qd, Vector3d(0, 0, -p.g0));
    EXPECT_LT(relErr(dyn.M, reference::polar2r::inertia(p, q)), 1e-12);
    EXPECT_LT(relErr(dyn.c, reference::polar2r::coriolis(p, q, qd)), 1e-12);
    EXPECT_LT(relErr(dyn.g, reference::polar2r::gravity(p, q)), 1e-12);
  }
}

class Spatial4R : public ::testing::TestWithParam<const char*> {};

TEST_P(Spatial4R, DynamicsPoseAndJacobianMatchTheReference) {
  auto m = sim::loadModel(GetParam());
  ASSERT_EQ(m->nv, 4);
  const auto links = spatial4r();
  test::PointTerms tcp(m.get(), "tcp");
  sim::DataPtr d(mj_makeData(m.get()));
  const bool urdf = std::string(GetParam()).find(".urdf") != std::string::npos;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2);
  for (int k = 0; k < 120; ++k) {
    VectorXd q(4), qd(4);
    for (int i = 0; i < 4; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
    }
    tcp.evaluate(q, qd);
    const auto dyn = reference::dhDynamics(links, q, qd, Vector3d(0, 0, -9.81));
    EXPECT_LT(relErr(tcp.M(), dyn.M), 1e-9);
    EXPECT_LT(relErr(tcp.bias(), dyn.c + dyn.g), 1e-9);
    // Frame 4 pose and the TCP, (0, 0.1, 0.2) in frame 4.
    const Eigen::Matrix4d T04 = reference::dhFrames(links, q).back();
    const Vector3d tcp_expected = (T04 * Eigen::Vector4d(0, 0.1, 0.2, 1)).head<3>();
    EXPECT_LT((tcp.p() - tcp_expected).norm(), 1e-12);
    for (int i = 0; i < 4; ++i) d->qpos[i] = q[i];
    mj_kinematics(m.get(), d.get());
    const double* mat = urdf ? d->xmat + 9 * mj_name2id(m.get(), mjOBJ_BODY, "frame4")
                             : d->site_xmat + 9 * mj_name2id(m.get(), mjOBJ_SITE, "frame4");
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
    EXPECT_LT((R - T04.block<3, 3>(0, 0)).norm(), 1e-12);
    EXPECT_LT(relErr(tcp.J(), reference::dhPointJacobian(links, q, tcp_expected)), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(MjcfAndUrdf, Spatial4R, ::testing::Values("models/spatial4r.xml", "models/spatial4r.urdf"),
                         [](const auto& info) { return info.index == 0 ? std::string("mjcf") : std::string("urdf"); });

TEST(Spatial4RTwins, UrdfdomParsesTheSameJoints) {
  const auto urdf = urdf::parseURDFFile(sim::resolveModelPath("models/spatial4r.urdf"));
  ASSERT_TRUE(urdf);
  auto m = sim::loadModel("models/spatial4r.xml");
  for (int i = 1; i <= 4; ++i) {
    const std::string name = "q" + std::to_string(i);
    ASSERT_TRUE(urdf->getJoint(name)) << name;
    EXPECT_EQ(urdf->getJoint(name)->type, urdf::Joint::CONTINUOUS);
    EXPECT_EQ(m->jnt_type[mj_name2id(m.get(), mjOBJ_JOINT, name.c_str())], mjJNT_HINGE);
  }
}

}  // namespace
}  // namespace robosim::spatial4r_model_test
