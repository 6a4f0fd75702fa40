#include "scenarios/reference/second_order_response.h"

#include <cmath>

#include <gtest/gtest.h>

namespace robosim::reference {
namespace {

struct Case {
  double kp, kd;
  SecondOrderResponse::Regime regime;
};

const char* regimeName(SecondOrderResponse::Regime r) {
  switch (r) {
    case SecondOrderResponse::Regime::kCritical: return "critical";
    case SecondOrderResponse::Regime::kUnderdamped: return "underdamped";
    case SecondOrderResponse::Regime::kOverdamped: return "overdamped";
  }
  return "?";
}
// The case as ctest lists it ("kp 4, kd 4, critical"), not as raw bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << "kp " << c.kp << ", kd " << c.kd << ", " << regimeName(c.regime); }

class SecondOrder : public ::testing::TestWithParam<Case> {};

// Against a fine RK4 integration of the ODE, independent of the closed form.
TEST_P(SecondOrder, MatchesNumericalIntegration) {
  const Case c = GetParam();
  const double e0 = -1.8, ed0 = 0.7;
  SecondOrderResponse r(c.kp, c.kd, e0, ed0);
  EXPECT_EQ(r.regime(), c.regime);
  EXPECT_NEAR(r.value(0), e0, 1e-14);
  EXPECT_NEAR(r.rate(0), ed0, 1e-13);
  double x = e0, v = ed0, t = 0;
  const double h = 1e-4;
  auto f = [&](double xx, double vv) { return -c.kd * vv - c.kp * xx; };
  double max_err = 0;
  for (int k = 0; k < 30000; ++k) {
    const double k1x = v, k1v = f(x, v);
    const double k2x = v + h / 2 * k1v, k2v = f(x + h / 2 * k1x, v + h / 2 * k1v);
    const double k3x = v + h / 2 * k2v, k3v = f(x + h / 2 * k2x, v + h / 2 * k2v);
    const double k4x = v + h * k3v, k4v = f(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    max_err = std::max({max_err, std::abs(x - r.value(t)), std::abs(v - r.rate(t))});
  }
  EXPECT_LT(max_err, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Regimes, SecondOrder,
                         ::testing::Values(Case{4, 4, SecondOrderResponse::Regime::kCritical},
                                           Case{16, 8, SecondOrderResponse::Regime::kCritical},
                                           Case{25, 10, SecondOrderResponse::Regime::kCritical},
                                           Case{4, 1, SecondOrderResponse::Regime::kUnderdamped},
                                           Case{4, 10, SecondOrderResponse::Regime::kOverdamped},
                                           Case{0, 3, SecondOrderResponse::Regime::kOverdamped},
                                           Case{9, 0, SecondOrderResponse::Regime::kUnderdamped}),
                         [](const auto& info) {
                           return "kp" + std::to_string(static_cast<int>(info.param.kp)) + "_kd" +
                                  std::to_string(static_cast<int>(info.param.kd)) + "_" + regimeName(info.param.regime);
                         });

}  // namespace
}  // namespace robosim::reference
