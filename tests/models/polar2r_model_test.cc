// Polar 2R (seed 003 ex. 3), with and without payload, MJCF and URDF: MuJoCo's M, bias
// and tip Jacobian against the hand-derived closed form, the tip pose against the DH
// table, and the payload twin's difference against the payload's own inertia.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "scenarios/reference/dh.h"
#include "scenarios/reference/polar2r.h"
#include "sim/model_loader.h"
#include "tests/support/compare.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::polar2r_model_test {
namespace {

namespace pr = reference::polar2r;
using Eigen::Vector2d;

using test::relErr;

struct Case {
  const char* path;
  bool payload;
};

pr::Params params(bool payload) {
  pr::Params p;
  if (payload) {
    p.mp = 2;
    p.Ipx = 0.01;
    p.Ipy = 0.02;
    p.Ipz = 0.03;
  }
  return p;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.path << (c.payload ? " with the payload" : ""); }

class Polar2R : public ::testing::TestWithParam<Case> {};

TEST_P(Polar2R, DynamicsAndKinematicsMatchClosedFormAndDh) {
  auto m = sim::loadModel(GetParam().path);
  ASSERT_EQ(m->nv, 2);
  const pr::Params p = params(GetParam().payload);
  test::PointTerms terms(m.get(), "tip");
  sim::DataPtr d(mj_makeData(m.get()));
  const int tip_site = mj_name2id(m.get(), mjOBJ_SITE, "tip");
  const int tip_body = mj_name2id(m.get(), mjOBJ_BODY, "tip");
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2);
  for (int k = 0; k < 120; ++k) {
    const Vector2d q(angle(rng), angle(rng)), qd(rate(rng), rate(rng));
    terms.evaluate(q, qd);
    EXPECT_LT(relErr(terms.M(), pr::inertia(p, q)), 1e-9);
    EXPECT_LT(relErr(terms.bias(), pr::coriolis(p, q, qd) + pr::gravity(p, q)), 1e-9);
    EXPECT_LT(relErr(terms.J(), pr::tipJacobian(p, q)), 1e-12);
    // Pose of DH frame 2: MuJoCo's site (or body) frame against the DH chain.
    d->qpos[0] = q[0];
    d->qpos[1] = q[1];
    mj_kinematics(m.get(), d.get());
    const Eigen::Matrix4d T = reference::dhChain(pr::dhTable(p, q));
    const double* pos = tip_site >= 0 ? d->site_xpos + 3 * tip_site : d->xpos + 3 * tip_body;
    const double* mat = tip_site >= 0 ? d->site_xmat + 9 * tip_site : d->xmat + 9 * tip_body;
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(pos) - T.block<3, 1>(0, 3)).norm(), 1e-12);
    EXPECT_LT((R - T.block<3, 3>(0, 0)).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Polar2R,
                         ::testing::Values(Case{"models/polar2r.xml", false}, Case{"models/polar2r_payload.xml", true},
                                           Case{"models/polar2r.urdf", false},
                                           Case{"models/polar2r_payload.urdf", true}),
                         [](const auto& info) {
                           std::string n = info.param.path;
                           n = n.substr(7);
                           for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

TEST(Polar2RTwins, PayloadTwinDiffersByExactlyThePayload) {
  auto with = sim::loadModel("models/polar2r_payload.xml");
  auto without = sim::loadModel("models/polar2r.xml");
  test::PointTerms tw(with.get(), "tip"), to(without.get(), "tip");
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 100; ++k) {
    const Vector2d q(u(rng), u(rng)), qd(u(rng), u(rng));
    tw.evaluate(q, qd);
    to.evaluate(q, qd);
    // Seed 003 eq. (39): M_p = diag(Ipx + (Ipy + m_p a2^2 - Ipx) c2^2, Ipz + m_p a2^2).
    const double c2 = std::cos(q[1]), mp = 2, a2 = 0.6;
    Eigen::Matrix2d Mp;
    Mp << 0.01 + (0.02 + mp * a2 * a2 - 0.01) * c2 * c2, 0, 0, 0.03 + mp * a2 * a2;
    EXPECT_LT(relErr(tw.M() - to.M(), Mp), 1e-9);
  }
}

TEST(Polar2RTwins, MjcfAndUrdfAgreeAndUrdfdomParses) {
  for (const char* name : {"polar2r", "polar2r_payload"}) {
    auto a = sim::loadModel(std::string("models/") + name + ".xml");
    auto b = sim::loadModel(std::string("models/") + name + ".urdf");
    test::PointTerms ta(a.get(), "tip"), tb(b.get(), "tip");
    for (int k = 0; k < 100; ++k) {
      const Vector2d q(0.07 * k, -0.05 * k), qd(std::sin(k), std::cos(k));
      ta.evaluate(q, qd);
      tb.evaluate(q, qd);
      EXPECT_LT(relErr(ta.M(), tb.M()), 1e-9) << name;
      EXPECT_LT(relErr(ta.bias(), tb.bias()), 1e-9) << name;
      EXPECT_LT((ta.p() - tb.p()).norm(), 1e-12) << name;
    }
    const auto urdf = urdf::parseURDFFile(sim::resolveModelPath(std::string("models/") + name + ".urdf"));
    ASSERT_TRUE(urdf) << name;
    for (const char* j : {"q1", "q2"}) {
      ASSERT_TRUE(urdf->getJoint(j)) << j;
      EXPECT_EQ(urdf->getJoint(j)->type, urdf::Joint::CONTINUOUS);
      EXPECT_EQ(a->jnt_type[mj_name2id(a.get(), mjOBJ_JOINT, j)], mjJNT_HINGE);
      EXPECT_EQ(a->jnt_limited[mj_name2id(a.get(), mjOBJ_JOINT, j)], 0);
    }
  }
}

}  // namespace
}  // namespace robosim

namespace robosim {
namespace {
namespace pr2 = reference::polar2r;

// The payload's minimal coefficients: the difference of the closed forms with and without it is
// linear in rho (seed 003 eq. (40)-(43)), and pi = T^-1 rho inverts rho = T pi.
TEST(Polar2rPayload, CoefficientsParametrizeThePayloadsContribution) {
  pr2::Params with, without;
  with.mp = 2;
  with.Ipx = 0.01;
  with.Ipy = 0.02;
  with.Ipz = 0.03;
  const Eigen::Vector4d rho = pr2::payloadCoefficients(with);
  const Eigen::Vector2d q(0.4, -0.9);
  const Eigen::Matrix2d dM = pr2::inertia(with, q) - pr2::inertia(without, q);
  const double c2 = std::cos(q[1]);
  EXPECT_NEAR(dM(0, 0), rho[0] + rho[1] * c2 * c2, 1e-14);
  EXPECT_NEAR(dM(1, 1), rho[2], 1e-14);
  EXPECT_NEAR((pr2::gravity(with, q) - pr2::gravity(without, q))[1], rho[3] * with.a2 * with.g0 * c2, 1e-12);
  const Eigen::Vector4d pi = pr2::payloadParameters(rho, with.a2);
  EXPECT_LT((pi - Eigen::Vector4d(0.01, 0.02, 0.03, 2)).norm(), 1e-15);
}

}  // namespace
}  // namespace robosim::polar2r_model_test
