#include "controllers/slotine_li.h"

#include <random>

#include <gtest/gtest.h>

#include "controllers/polar2r_payload_regressor.h"
#include "core/errors.h"
#include "core/joint_references.h"
#include "scenarios/reference/polar2r.h"
#include "sim/model_loader.h"

namespace robosim::controllers {
namespace {

namespace pr = reference::polar2r;
using Eigen::Vector2d;
using Eigen::Vector4d;
using Vec = Eigen::VectorXd;

pr::Params payload() {
  pr::Params p;
  p.mp = 2;
  p.Ipx = 0.01;
  p.Ipy = 0.02;
  p.Ipz = 0.03;
  return p;
}

// The regressor times the true coefficients is the payload's part of M a + C(q, q̇) v + g, from
// the hand-derived model with and without payload (Christoffel factorization).
TEST(Polar2rPayloadRegressor, ReproducesThePayloadsDynamics) {
  const Polar2rPayloadRegressor Y(0.6, 9.81);
  const pr::Params with = payload(), without;
  const Vector4d rho = pr::payloadCoefficients(with);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-2, 2);
  Eigen::MatrixXd y(2, 4);
  for (int k = 0; k < 200; ++k) {
    const Vector2d q(u(rng), u(rng)), qd(u(rng), u(rng)), v(u(rng), u(rng)), a(u(rng), u(rng));
    Y.evaluate(q, qd, v, a, y);
    const Vector2d full = pr::inertia(with, q) * a + pr::coriolisMatrix(with, q, qd) * v + pr::gravity(with, q);
    const Vector2d base =
        pr::inertia(without, q) * a + pr::coriolisMatrix(without, q, qd) * v + pr::gravity(without, q);
    EXPECT_LT((y * rho - (full - base)).norm(), 1e-12 * (1 + full.norm()));
  }
}

TEST(SlotineLi, TheLawAgainstItsClosedFormOnTheModelWithoutPayload) {
  auto m = sim::loadModel("models/polar2r.xml");
  core::ModelTerms terms(m.get(), {});
  SlotineLiParams p;
  p.kp = Vector2d(100, 100);
  p.kd = Vector2d(20, 40);
  p.gamma = Vector4d(1, 2, 3, 4).asDiagonal();
  p.reference = std::make_shared<core::SinusoidReference>(
      Vector2d(0, 0.3), std::vector<core::SinusoidReference::Term>{{0, 1.0, 1.0, 0}, {1, 0.5, 2.0, 0.3}});
  p.regressor = std::make_shared<Polar2rPayloadRegressor>(0.6, 9.81);
  SlotineLi c(p);
  c.configure(terms);
  core::ControllerOutput out;
  out.command.value.setZero(2);
  out.state_dot.setZero(4);
  out.signals.setZero(4);
  core::Observation obs;
  obs.model = &terms;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  Vec qd(2), vd(2), ad(2);
  Eigen::MatrixXd Y(2, 4);
  for (int k = 0; k < 50; ++k) {
    obs.t = 3 * std::abs(u(rng));
    obs.q = Vector2d(u(rng), u(rng));
    obs.qd = Vector2d(u(rng), u(rng));
    terms.evaluate(obs.q.data(), obs.qd.data());
    const Vec rho_hat = Vector4d(u(rng), u(rng), u(rng), u(rng));
    c.compute(obs, rho_hat, out);
    p.reference->evaluate(obs.t, qd, vd, ad);
    const Vector2d lambda = p.kp.cwiseQuotient(p.kd), e = qd - obs.q, ed = vd - obs.qd;
    const Vector2d qr_d = vd + lambda.cwiseProduct(e), qr_dd = ad + lambda.cwiseProduct(ed), s = ed + lambda.cwiseProduct(e);
    p.regressor->evaluate(obs.q, obs.qd, qr_d, qr_dd, Y);
    const pr::Params known;
    const Vector2d tau = pr::inertia(known, obs.q) * qr_dd + pr::coriolisMatrix(known, obs.q, obs.qd) * qr_d +
                         pr::gravity(known, obs.q) + Y * rho_hat + p.kp.cwiseProduct(e) + p.kd.cwiseProduct(ed);
    EXPECT_LT((out.command.value - tau).norm(), 1e-9 * (1 + tau.norm()));
    EXPECT_LT((out.state_dot - p.gamma * Y.transpose() * s).norm(), 1e-12 * (1 + out.state_dot.norm()));
  }
}

TEST(SlotineLi, ValidatesGains) {
  SlotineLiParams p;
  p.kp = Vector2d(1, 1);
  p.kd = Vector2d(1, 1);
  p.gamma = Eigen::Matrix3d::Identity();
  p.reference = std::make_shared<core::ConstantReference>(Vector2d::Zero());
  p.regressor = std::make_shared<Polar2rPayloadRegressor>(0.6, 9.81);
  try {
    SlotineLi c(p);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("Gamma must be 4 x 4"), std::string::npos) << e.what();
  }
  p.gamma = -Eigen::Matrix4d::Identity();
  EXPECT_THROW(SlotineLi{p}, core::ConfigError);
  p.gamma = Eigen::Matrix4d::Identity();
  p.kd = Vector2d(1, 0);
  EXPECT_THROW(SlotineLi{p}, core::ConfigError);
}

}  // namespace
}  // namespace robosim::controllers
