// Planar 2R and 3R robots (horizontal and vertical-plane variants, MJCF and URDF twins):
// MuJoCo's M, bias and end-effector Jacobian against the planar closed form of the
// kinematics and the DH Lagrangian reference (uniform 1 kg, 1 m rods).
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "scenarios/reference/dh_lagrangian.h"
#include "sim/model_loader.h"
#include "tests/support/compare.h"
#include "sim/model_params.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::planar_model_test {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

using test::relErr;

struct Case {
  const char* name;
  int n;
  bool vertical;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name << " (" << c.n << " links" << (c.vertical ? ", vertical)" : ")"); }

class Planar : public ::testing::TestWithParam<Case> {};

// Uniform thin rods, as the exercises state: m L^2 / 12 about the centre, normal to the rod, none
// about it.
std::vector<reference::DhLink> rods(int n, double L = 1, double m = 1) {
  std::vector<reference::DhLink> links(n);
  for (auto& l : links) {
    l.row = {0, L, 0, 0};
    l.mass = m;
    l.com_i = Vector3d(-L / 2, 0, 0);  // in DH frame i, at the link's far end
    l.inertia_i = Vector3d(0, m * L * L / 12, m * L * L / 12).asDiagonal();
  }
  return links;
}

// p = L sum_k (cos, sin)(q1 + ... + qk):  J(:, j) = sum_{k >= j} L (-sin, cos)(q1 + ... + qk).
Eigen::Matrix<double, 2, Eigen::Dynamic> planarJacobian(const VectorXd& q) {
  const int n = static_cast<int>(q.size());
  Eigen::Matrix<double, 2, Eigen::Dynamic> J = Eigen::MatrixXd::Zero(2, n);
  double phi = 0;
  for (int k = 0; k < n; ++k) {
    phi += q[k];
    for (int j = 0; j <= k; ++j) J.col(j) += Eigen::Vector2d(-std::sin(phi), std::cos(phi));
  }
  return J;
}

TEST_P(Planar, MjcfAndUrdfMatchTheReference) {
  const Case c = GetParam();
  // Base frame of the formulas in world coordinates: the vertical variants turn x-y into x-z.
  const Eigen::Matrix3d R_WB =
      c.vertical ? Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  const Vector3d gravity_B = R_WB.transpose() * Vector3d(0, 0, -9.81);
  for (const char* ext : {".xml", ".urdf"}) {
    auto m = sim::loadModel(std::string("models/") + c.name + ext);
    ASSERT_EQ(m->nv, c.n) << ext;
    test::PointTerms ee(m.get(), "ee");
    std::mt19937 rng(c.n * 10 + c.vertical);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2);
    for (int k = 0; k < 110; ++k) {
      VectorXd q(c.n), qd(c.n);
      for (int i = 0; i < c.n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
      }
      ee.evaluate(q, qd);
      const auto dyn = reference::dhDynamics(rods(c.n), q, qd, gravity_B);
      EXPECT_LT(relErr(ee.M(), dyn.M), 1e-9) << ext;
      EXPECT_LT(relErr(ee.bias(), dyn.c + dyn.g), 1e-9) << ext;
      if (!c.vertical) {
        EXPECT_LT(dyn.g.norm(), 1e-12) << "horizontal plane: no gravity torque";
      }
      const Eigen::MatrixXd J_B = R_WB.transpose() * ee.J();
      EXPECT_LT(relErr(J_B.topRows(2), planarJacobian(q)), 1e-12) << ext;
      EXPECT_LT(J_B.row(2).norm(), 1e-12) << ext;
    }
  }
  const auto urdf = urdf::parseURDFFile(sim::resolveModelPath(std::string("models/") + c.name + ".urdf"));
  ASSERT_TRUE(urdf);
  for (int i = 1; i <= c.n; ++i) EXPECT_TRUE(urdf->getJoint("q" + std::to_string(i)));
}

INSTANTIATE_TEST_SUITE_P(Models, Planar,
                         ::testing::Values(Case{"planar2r", 2, false}, Case{"planar2r_vertical", 2, true},
                                           Case{"planar3r", 3, false}, Case{"planar3r_vertical", 3, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// Seed 002 ex. 3 uses l = 2: the scenario parameter rewrites the plant's links, into the same thin
// rods in the MJCF (whose capsules are drawn 4 cm thick) and its URDF twin (which draws none).
TEST(PlanarLinkLength, SetLengthAndMassChangeThePlantOfBothTwins) {
  for (const char* ext : {".xml", ".urdf"}) {
    SCOPED_TRACE(ext);
    auto m = sim::loadModel(std::string("models/planar3r_vertical") + ext);
    for (int i = 1; i <= 3; ++i) sim::setPlanarLinkLength(m.get(), i, 2.0, 1.5);
    sim::finalizeParams(m.get());
    test::PointTerms ee(m.get(), "ee");
    const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
    std::mt19937 rng(30);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int k = 0; k < 100; ++k) {
      VectorXd q(3), qd(3);
      for (int i = 0; i < 3; ++i) {
        q[i] = u(rng);
        qd[i] = u(rng);
      }
      ee.evaluate(q, qd);
      const auto dyn = reference::dhDynamics(rods(3, 2.0, 1.5), q, qd, R_WB.transpose() * Vector3d(0, 0, -9.81));
      EXPECT_LT(relErr(ee.M(), dyn.M), 1e-9);
      EXPECT_LT(relErr(ee.bias(), dyn.c + dyn.g), 1e-9);
      EXPECT_LT(relErr((R_WB.transpose() * ee.J()).topRows(2), 2.0 * planarJacobian(q)), 1e-12);
    }
    EXPECT_THROW(sim::setPlanarLinkLength(m.get(), 4, 1.0, 1.0), sim::ModelError);
    EXPECT_THROW(sim::setPlanarLinkLength(m.get(), 1, -1.0, 1.0), sim::ModelError);
  }
}

}  // namespace
}  // namespace robosim::planar_model_test
