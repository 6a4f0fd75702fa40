// Closed-form solution of the linear error dynamics  e'' + kd e' + kp e = 0,
// e(0) = e0, e'(0) = ed0, in all three regimes. Used by checks as the independent
// prediction of what an exactly linearized closed loop must do.
#pragma once

namespace robosim::reference {

class SecondOrderResponse {
 public:
  enum class Regime { kOverdamped, kCritical, kUnderdamped };

  SecondOrderResponse(double kp, double kd, double e0, double ed0);
  double value(double t_s) const;  // e(t)
  double rate(double t_s) const;   // e'(t)
  double acceleration(double t_s) const;  // e''(t), differentiated from the solution itself
  Regime regime() const { return regime_; }
  const char* regimeName() const;

 private:
  Regime regime_;
  double e0_;  // e(0); e'(0) enters only through the coefficients below
  double r1_ = 0, r2_ = 0, c1_ = 0, c2_ = 0;  // overdamped: c1 e^{r1 t} + c2 e^{r2 t}
  double r_ = 0, b_ = 0;                      // critical:   (e0 + b t) e^{r t}
  double sigma_ = 0, omega_ = 0, B_ = 0;      // underdamped: e^{sigma t}(e0 cos wt + B sin wt)
};

}  // namespace robosim::reference
