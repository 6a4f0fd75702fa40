// The RP planar robot: MuJoCo's M(q), bias c(q, qd) (+ g = 0), site Jacobian and J̇q̇ for
// the MJCF and its URDF twin against the closed form of the exercise's Lagrangian.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "scenarios/reference/rp_planar.h"
#include "sim/model_loader.h"
#include "tests/support/compare.h"
#include "sim/model_params.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::rp_planar_model_test {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;

struct ModelCase {
  const char* path;
  const char* point;  // the MJCF has a site "ee", the URDF a body "ee"
};

void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.path << " (" << c.point << ")"; }

class RpPlanarModel : public ::testing::TestWithParam<ModelCase> {};

using test::relErr;

void applyParams(mjModel* m, const rp::Params& p) {
  sim::setBodyMass(m, "link2", p.m2);
  sim::setBodyCom(m, "link2", Eigen::Vector3d(-p.dc2, 0, 0));
  sim::setBodyInertia(m, "link1", Eigen::Vector3d::Constant(p.I1));
  sim::setBodyInertia(m, "link2", Eigen::Vector3d::Constant(p.I2));
  sim::finalizeParams(m);
}

void expectMatchesClosedForm(const mjModel* m, const char* point, const rp::Params& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), length(0.3, 6.0), rate(-3, 3);
  test::PointTerms terms(m, point);
  for (int k = 0; k < 120; ++k) {
    const Vector2d q(angle(rng), length(rng)), qd(rate(rng), rate(rng));
    terms.evaluate(q, qd);
    EXPECT_LT(relErr(terms.M(), rp::inertia(p, q)), 1e-9) << "M at q = " << q.transpose();
    // Horizontal plane: the bias is the Coriolis/centrifugal vector alone (g = 0).
    EXPECT_LT(relErr(terms.bias(), rp::coriolis(p, q, qd)), 1e-9) << "c at q = " << q.transpose();
    EXPECT_LT(relErr(terms.p().head<2>(), rp::position(q)), 1e-12);
    EXPECT_NEAR(terms.p().z(), 0.0, 1e-12);
    EXPECT_LT(relErr(terms.J().topRows<2>(), rp::jacobian(q)), 1e-12);
    EXPECT_LT(relErr(terms.Jdot_qd().head<2>(), rp::jacobianDotQd(q, qd)), 1e-9);
  }
}

TEST_P(RpPlanarModel, DefaultParametersMatchClosedForm) {
  auto m = sim::loadModel(GetParam().path);
  std::mt19937 rng(7);
  expectMatchesClosedForm(m.get(), GetParam().point, {10, 2.5, 20, 20}, rng);
}

TEST_P(RpPlanarModel, SetParametersChangeThePlant) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mass(0.5, 20), dist(-1, 4), inertia(0.1, 50);
  for (int k = 0; k < 5; ++k) {
    auto m = sim::loadModel(GetParam().path);
    const rp::Params p{mass(rng), dist(rng), inertia(rng), inertia(rng)};
    applyParams(m.get(), p);
    expectMatchesClosedForm(m.get(), GetParam().point, p, rng);
  }
}

INSTANTIATE_TEST_SUITE_P(MjcfAndUrdf, RpPlanarModel,
                         ::testing::Values(ModelCase{"models/rp_planar.xml", "ee"},
                                           ModelCase{"models/rp_planar.urdf", "ee"}),
                         [](const auto& info) { return std::string(info.param.path).find(".urdf") != std::string::npos ? "urdf" : "mjcf"; });

TEST(RpPlanarTwins, MjcfAndUrdfAgree) {
  auto a = sim::loadModel("models/rp_planar.xml");
  auto b = sim::loadModel("models/rp_planar.urdf");
  test::PointTerms ta(a.get(), "ee"), tb(b.get(), "ee");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 100; ++k) {
    const Vector2d q(u(rng), 1 + std::abs(u(rng))), qd(u(rng), u(rng));
    ta.evaluate(q, qd);
    tb.evaluate(q, qd);
    EXPECT_LT(relErr(ta.M(), tb.M()), 1e-9);
    EXPECT_LT(relErr(ta.bias(), tb.bias()), 1e-9);
    EXPECT_LT((ta.p() - tb.p()).norm(), 1e-9);
  }
}

TEST(RpPlanarTwins, UrdfdomParsesTheTwinWithTheSameJoints) {
  const auto urdf = urdf::parseURDFFile(sim::resolveModelPath("models/rp_planar.urdf"));
  ASSERT_TRUE(urdf);
  auto m = sim::loadModel("models/rp_planar.xml");
  const auto q1 = urdf->getJoint("q1");
  const auto q2 = urdf->getJoint("q2");
  ASSERT_TRUE(q1 && q2);
  EXPECT_EQ(q1->type, urdf::Joint::CONTINUOUS);
  EXPECT_EQ(m->jnt_type[mj_name2id(m.get(), mjOBJ_JOINT, "q1")], mjJNT_HINGE);
  EXPECT_EQ(q2->type, urdf::Joint::PRISMATIC);
  const int j2 = mj_name2id(m.get(), mjOBJ_JOINT, "q2");
  EXPECT_EQ(m->jnt_type[j2], mjJNT_SLIDE);
  ASSERT_TRUE(q2->limits);
  EXPECT_DOUBLE_EQ(q2->limits->lower, m->jnt_range[2 * j2]);
  EXPECT_DOUBLE_EQ(q2->limits->upper, m->jnt_range[2 * j2 + 1]);
}

}  // namespace
}  // namespace robosim::rp_planar_model_test
