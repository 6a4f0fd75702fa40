// ModelTerms against finite differences and MuJoCo's own forward dynamics, on a small
// spatial robot (so the J̇q̇ construction is exercised in 3-D, not only in the plane).
#include "sim/model_terms.h"

#include <random>

#include <gtest/gtest.h>

namespace robosim::sim {
namespace {

const char* kSpatial = R"(
<mujoco>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="a" pos="0 0 0.3">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.05"/>
      <body name="b" pos="0.4 0 0" euler="0.3 0 0">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0.1 0" size="0.04"/>
        <body name="c" pos="0.3 0.1 0">
          <joint name="j3" type="slide" axis="1 0 0.5"/>
          <geom type="box" size="0.05 0.03 0.02"/>
          <site name="tip" pos="0.1 0.05 -0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

using Vec = Eigen::VectorXd;

Eigen::Vector3d pointAt(ModelTerms& t, const Vec& q) {
  t.evaluate(q, Vec::Zero(q.size()));
  return t.p();
}

class ModelTermsPoint : public ::testing::TestWithParam<const char*> {};

TEST_P(ModelTermsPoint, JacobianAndJdotQdMatchFiniteDifferences) {
  auto m = loadModelFromString(kSpatial);
  ModelTerms terms(m.get(), GetParam());
  ModelTerms probe(m.get(), GetParam());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const double eps = 1e-5;
  for (int k = 0; k < 100; ++k) {
    Vec q(3), qd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    terms.evaluate(q, qd);
    for (int i = 0; i < 3; ++i) {
      Vec dq = Vec::Zero(3);
      dq[i] = eps;
      const Eigen::Vector3d col = (pointAt(probe, q + dq) - pointAt(probe, q - dq)) / (2 * eps);
      EXPECT_LT((terms.J().col(i) - col).norm(), 1e-8) << "column " << i;
    }
    // Along q(t) = q + t qd (no joint acceleration), p'' = J̇ q̇.
    const double h = 1e-4;
    const Eigen::Vector3d acc =
        (pointAt(probe, q + h * qd) - 2 * pointAt(probe, q) + pointAt(probe, q - h * qd)) / (h * h);
    EXPECT_LT((terms.Jdot_qd() - acc).norm(), 2e-5 * (1 + acc.norm())) << "at sample " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(SiteAndBody, ModelTermsPoint, ::testing::Values("tip", "c"));

TEST(ModelTerms, InertiaAndBiasReproduceForwardDynamics) {
  auto m = loadModelFromString(kSpatial);
  DataPtr d(mj_makeData(m.get()));
  ModelTerms terms(m.get(), "tip");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 100; ++k) {
    Vec q(3), qd(3), tau(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      tau[i] = 5 * u(rng);
    }
    for (int i = 0; i < 3; ++i) {
      d->qpos[i] = q[i];
      d->qvel[i] = qd[i];
      d->qfrc_applied[i] = tau[i];
    }
    mj_forward(m.get(), d.get());
    terms.evaluate(q, qd);
    const Vec qacc = Eigen::Map<const Vec>(d->qacc, 3);
    EXPECT_LT((terms.M() * qacc + terms.bias() - tau).norm(), 1e-9 * (1 + tau.norm()));
    // extract() from a forwarded mjData gives the same terms as evaluate().
    ModelTerms from_data(m.get(), "tip");
    from_data.extract(d.get());
    EXPECT_LT((from_data.M() - terms.M()).norm(), 1e-12);
    EXPECT_LT((from_data.Jdot_qd() - terms.Jdot_qd()).norm(), 1e-12);
  }
}

TEST(ModelTerms, UnknownPointIsAModelError) {
  auto m = loadModelFromString(kSpatial);
  EXPECT_THROW(ModelTerms(m.get(), "nowhere"), ModelError);
}

}  // namespace
}  // namespace robosim::sim
