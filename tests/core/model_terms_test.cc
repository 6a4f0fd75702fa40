// ModelTerms against finite differences, MuJoCo's own forward dynamics and the hand-derived
// polar 2R, on a small spatial robot (so the J̇q̇ construction is exercised in 3-D).
#include "core/model_terms.h"

#include <random>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "scenarios/reference/polar2r.h"
#include "sim/model_loader.h"
#include "sim/model_params.h"
#include "tests/support/alloc_counter.h"

namespace robosim::core {
namespace {

const char* kSpatial = R"(
<mujoco>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="a" pos="0 0 0.3">
      <joint name="j1" type="hinge" axis="0 0 1" stiffness="3" damping="0.4"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.05"/>
      <body name="b" pos="0.4 0 0" euler="0.3 0 0">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0.1 0" size="0.04"/>
        <body name="c" pos="0.3 0.1 0">
          <joint name="j3" type="slide" axis="1 0 0.5"/>
          <geom type="box" size="0.05 0.03 0.02"/>
          <site name="tip" pos="0.1 0.05 -0.02" euler="0.2 -0.4 0.7"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

using Vec = Eigen::VectorXd;

struct Sample {
  Vec q, qd;
};
std::vector<Sample> samples(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<Sample> s;
  for (int k = 0; k < n; ++k) {
    Vec q(3), qd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    s.push_back({q, qd});
  }
  return s;
}

Frame frameAt(ModelTerms& t, const Vec& q) {
  t.evaluate(q.data(), Vec::Zero(q.size()).eval().data());
  return t.frame(0);
}

class Frames : public ::testing::TestWithParam<const char*> {};

TEST_P(Frames, PoseJacobianAndJdotQdMatchFiniteDifferences) {
  auto m = sim::loadModelFromString(kSpatial);
  ModelTerms terms(m.get(), {GetParam()}), probe(m.get(), {GetParam()});
  const double eps = 1e-5;
  for (const Sample& s : samples(100, 5)) {
    terms.evaluate(s.q.data(), s.qd.data());
    const Frame& F = terms.frame(0);
    EXPECT_TRUE((F.R.transpose() * F.R).isIdentity(1e-12));
    for (int i = 0; i < 3; ++i) {
      Vec dq = Vec::Zero(3);
      dq[i] = eps;
      const Frame a = frameAt(probe, s.q + dq), b = frameAt(probe, s.q - dq);
      EXPECT_LT((F.J.col(i).head<3>() - (a.p - b.p) / (2 * eps)).norm(), 1e-8) << "linear column " << i;
      // Angular column: w^ = dR/dq R^T.
      const Eigen::Matrix3d W = (a.R - b.R) / (2 * eps) * F.R.transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((F.J.col(i).tail<3>() - w).norm(), 1e-8) << "angular column " << i;
    }
    // Along q(t) = q + t qd (no joint acceleration): p'' = J̇q̇ (linear), and the angular part
    // is d/dt (J_w q̇) = (J_w(q + h qd) - J_w(q - h qd)) qd / 2h.
    const double h = 1e-4;
    const Frame p1 = frameAt(probe, s.q + h * s.qd), p0 = frameAt(probe, s.q), m1 = frameAt(probe, s.q - h * s.qd);
    const Eigen::Vector3d acc = (p1.p - 2 * p0.p + m1.p) / (h * h);
    EXPECT_LT((F.Jdot_qd.head<3>() - acc).norm(), 2e-5 * (1 + acc.norm()));
    const Eigen::Vector3d alpha = (p1.J.bottomRows(3) - m1.J.bottomRows(3)) * s.qd / (2 * h);
    EXPECT_LT((F.Jdot_qd.tail<3>() - alpha).norm(), 1e-6 * (1 + alpha.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(SiteAndBody, Frames, ::testing::Values("tip", "c"));

TEST(ModelTerms, GravityCoriolisAndPassiveForcesSeparately) {
  auto m = sim::loadModelFromString(kSpatial);
  sim::DataPtr d(mj_makeData(m.get()));
  ModelTerms terms(m.get(), {"tip"});
  for (const Sample& s : samples(100, 9)) {
    terms.evaluate(s.q.data(), s.qd.data());
    // g(q): MuJoCo's bias at zero velocity.
    for (int i = 0; i < 3; ++i) {
      d->qpos[i] = s.q[i];
      d->qvel[i] = 0;
    }
    mj_forward(m.get(), d.get());
    const Vec g = Eigen::Map<const Vec>(d->qfrc_bias, 3);
    EXPECT_LT((terms.gravity() - g).norm(), 1e-12 * (1 + g.norm()));
    EXPECT_LT((terms.coriolis() + terms.gravity() - terms.bias()).norm(), 1e-12);
    // Forward dynamics: M q'' + c + g = tau + passive (a joint spring and damper here).
    const Vec tau = 2 * s.qd.reverse();
    for (int i = 0; i < 3; ++i) {
      d->qvel[i] = s.qd[i];
      d->qfrc_applied[i] = tau[i];
    }
    mj_forward(m.get(), d.get());
    const Vec qacc = Eigen::Map<const Vec>(d->qacc, 3);
    EXPECT_NE(terms.passive()[0], 0.0);
    EXPECT_LT((terms.M() * qacc + terms.bias() - tau - terms.passive()).norm(), 1e-9 * (1 + tau.norm()));
    // extract() from a forwarded mjData gives the same terms as evaluate().
    ModelTerms from_data(m.get(), {"tip"});
    from_data.extract(d.get());
    EXPECT_LT((from_data.M() - terms.M()).norm(), 1e-12);
    EXPECT_LT((from_data.gravity() - terms.gravity()).norm(), 1e-12);
    EXPECT_LT((from_data.frame(0).Jdot_qd - terms.frame(0).Jdot_qd).norm(), 1e-12);
  }
}

TEST(ModelTerms, GravityFollowsTheModelsGravity) {
  auto m = sim::loadModelFromString(kSpatial);
  ModelTerms terms(m.get(), {});
  const Vec q = Eigen::Vector3d(0.2, -0.5, 0.1), qd = Vec::Zero(3);
  terms.evaluate(q.data(), qd.data());
  const Vec g = terms.gravity();
  sim::setGravityMagnitude(m.get(), 2 * 9.81);
  terms.evaluate(q.data(), qd.data());
  EXPECT_LT((terms.gravity() - 2 * g).norm(), 1e-12);
  m->opt.disableflags |= mjDSBL_GRAVITY;
  terms.evaluate(q.data(), qd.data());
  EXPECT_TRUE(terms.gravity().isZero());
}

// C(q, q̇) v by polarization: bilinear, C(q, q̇) q̇ = c, Ṁ - 2C skew-symmetric, and equal to the
// Christoffel matrix of the hand-derived polar 2R.
TEST(ModelTerms, CoriolisProductsAreTheChristoffelFactorization) {
  auto m = sim::loadModelFromString(kSpatial);
  ModelTerms terms(m.get(), {}), probe(m.get(), {});
  Vec out(3), col(3);
  for (const Sample& s : samples(50, 3)) {
    terms.evaluate(s.q.data(), s.qd.data());
    terms.coriolisTimes(s.qd, out);
    EXPECT_LT((out - terms.coriolis()).norm(), 1e-12 * (1 + out.norm()));
    Eigen::Matrix3d C;
    for (int j = 0; j < 3; ++j) {
      terms.coriolisTimes(Vec::Unit(3, j), col);
      C.col(j) = col;
    }
    const double h = 1e-6;
    probe.evaluate(Vec(s.q + h * s.qd).data(), s.qd.data());
    const Eigen::Matrix3d Mp = probe.M();
    probe.evaluate(Vec(s.q - h * s.qd).data(), s.qd.data());
    const Eigen::Matrix3d Mdot = (Mp - probe.M()) / (2 * h);
    const Eigen::Matrix3d N = Mdot - 2 * C;
    EXPECT_LT((N + N.transpose()).norm(), 1e-7 * (1 + Mdot.norm())) << "Mdot - 2C is not skew-symmetric";
  }
  auto polar = sim::loadModel("models/polar2r_payload.xml");
  ModelTerms pt(polar.get(), {});
  reference::polar2r::Params p;
  p.mp = 2;
  p.Ipx = 0.01;
  p.Ipy = 0.02;
  p.Ipz = 0.03;
  const Eigen::Vector2d q(0.3, -0.7), qd(1.1, -0.4), v(0.5, 2.0);
  pt.evaluate(q.data(), qd.data());
  Vec cv(2);
  pt.coriolisTimes(v, cv);
  EXPECT_LT((cv - reference::polar2r::coriolisMatrix(p, q, qd) * v).norm(), 1e-9);
}

// With a ball joint the products come from the polarization of MuJoCo's bias forces: C(q, q̇) q̇
// is c, and B(x, y) = C(q, x) y is symmetric.
TEST(ModelTerms, CoriolisProductsWithABallJoint) {
  auto m = sim::loadModelFromString(R"(<mujoco><worldbody><body pos="0 0 1">
      <joint name="ball" type="ball"/><geom type="capsule" fromto="0 0 0 0.3 0.1 -0.4" size="0.05"/>
      <body pos="0.3 0.1 -0.4"><joint name="elbow" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.04"/></body></body></worldbody></mujoco>)");
  ModelTerms terms(m.get(), {});
  Vec q(5), x(4), y(4), cx(4), cy(4), out(4);
  q << std::cos(0.4), std::sin(0.4) * 0.6, std::sin(0.4) * 0.8, 0, 0.7;
  x << 0.3, -1.1, 0.5, 0.9;
  y << -0.7, 0.2, 1.3, -0.4;
  terms.evaluate(q.data(), x.data());
  terms.coriolisTimes(x, out);
  EXPECT_LT((out - terms.coriolis()).norm(), 1e-12 * (1 + out.norm()));
  terms.coriolisTimes(y, cx);
  terms.evaluate(q.data(), y.data());
  terms.coriolisTimes(x, cy);
  EXPECT_LT((cx - cy).norm(), 1e-12 * (1 + cx.norm())) << "C(q, x) y = C(q, y) x";
}

TEST(ModelTerms, EvaluateAndCoriolisProductsDoNotAllocate) {
  auto m = sim::loadModelFromString(kSpatial);
  ModelTerms terms(m.get(), {"tip", "c"});
  const Vec q = Eigen::Vector3d(0.1, 0.2, 0.3), qd = Eigen::Vector3d(-0.3, 0.2, 0.5);
  Vec out(3);
  terms.evaluate(q.data(), qd.data());
  test::AllocationCounter counter;
  for (int k = 0; k < 10; ++k) {
    terms.evaluate(q.data(), qd.data());
    terms.coriolisTimes(qd, out);
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(ModelTerms, NamesAndErrors) {
  auto m = sim::loadModelFromString(kSpatial);
  try {
    ModelTerms t(m.get(), {"nowhere"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'nowhere'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tip"), std::string::npos) << "lists the sites: " << e.what();
  }
  ModelTerms t(m.get(), {});
  EXPECT_EQ(t.dofOfJoint("j3"), 2);
  EXPECT_EQ(t.dofName(1), "j2");
  EXPECT_STREQ(t.dofUnit(2), "m");
  EXPECT_STREQ(t.dofUnit(0), "rad");
  EXPECT_THROW(t.dofOfJoint("j9"), ConfigError);
  EXPECT_THROW(t.setActuated({true}), ConfigError);
  Vec out(3);
  EXPECT_THROW(t.coriolisTimes(Vec::Zero(3), out), std::logic_error) << "needs evaluate() first";
}

}  // namespace
}  // namespace robosim::core
