#include "scenarios/reference/second_order_response.h"

#include <algorithm>
#include <cmath>

namespace robosim::reference {

SecondOrderResponse::SecondOrderResponse(double kp, double kd, double e0, double ed0) : e0_(e0) {
  const double disc = kd * kd - 4 * kp;
  const double scale = std::max({kd * kd, 4 * std::abs(kp), 1e-300});
  if (std::abs(disc) <= 1e-12 * scale) {
    regime_ = Regime::kCritical;
    r_ = -kd / 2;
    b_ = ed0 - r_ * e0;
  } else if (disc > 0) {
    regime_ = Regime::kOverdamped;
    const double s = std::sqrt(disc);
    r1_ = (-kd + s) / 2;
    r2_ = (-kd - s) / 2;
    c1_ = (ed0 - r2_ * e0) / (r1_ - r2_);
    c2_ = e0 - c1_;
  } else {
    regime_ = Regime::kUnderdamped;
    sigma_ = -kd / 2;
    omega_ = std::sqrt(-disc) / 2;
    B_ = (ed0 - sigma_ * e0) / omega_;
  }
}

double SecondOrderResponse::value(double t) const {
  switch (regime_) {
    case Regime::kOverdamped:
      return c1_ * std::exp(r1_ * t) + c2_ * std::exp(r2_ * t);
    case Regime::kCritical:
      return (e0_ + b_ * t) * std::exp(r_ * t);
    case Regime::kUnderdamped:
      return std::exp(sigma_ * t) * (e0_ * std::cos(omega_ * t) + B_ * std::sin(omega_ * t));
  }
  return 0;
}

double SecondOrderResponse::rate(double t) const {
  switch (regime_) {
    case Regime::kOverdamped:
      return c1_ * r1_ * std::exp(r1_ * t) + c2_ * r2_ * std::exp(r2_ * t);
    case Regime::kCritical:
      return (b_ + r_ * (e0_ + b_ * t)) * std::exp(r_ * t);
    case Regime::kUnderdamped: {
      const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
      return std::exp(sigma_ * t) *
             (sigma_ * (e0_ * c + B_ * s) + omega_ * (-e0_ * s + B_ * c));
    }
  }
  return 0;
}

double SecondOrderResponse::acceleration(double t) const {
  switch (regime_) {
    case Regime::kOverdamped:
      return c1_ * r1_ * r1_ * std::exp(r1_ * t) + c2_ * r2_ * r2_ * std::exp(r2_ * t);
    case Regime::kCritical:
      return (2 * r_ * b_ + r_ * r_ * (e0_ + b_ * t)) * std::exp(r_ * t);
    case Regime::kUnderdamped: {
      // P = e0 cos + B sin, Q = -e0 sin + B cos: P' = w Q, Q' = -w P.
      const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
      const double P = e0_ * c + B_ * s, Q = -e0_ * s + B_ * c;
      return std::exp(sigma_ * t) * ((sigma_ * sigma_ - omega_ * omega_) * P + 2 * sigma_ * omega_ * Q);
    }
  }
  return 0;
}

const char* SecondOrderResponse::regimeName() const {
  switch (regime_) {
    case Regime::kOverdamped: return "overdamped";
    case Regime::kCritical: return "critically damped";
    case Regime::kUnderdamped: return "underdamped";
  }
  return "";
}

}  // namespace robosim::reference
