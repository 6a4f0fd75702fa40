#include "core/trajectory.h"

#include <cmath>
#include <string>

namespace robosim::core {

namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}
}  // namespace

BangCoastBang::BangCoastBang(double L, double V, double T) : L_(L), V_(V), T_(T) {
  if (!(L > 0) || !(V > 0) || !(T > 0)) {
    throw TrajectoryError("bang-coast-bang needs L > 0, V > 0, T > 0 (got L=" + num(L) + ", V=" + num(V) +
                          ", T=" + num(T) + ")");
  }
  // T = (L A + V^2) / (A V)  =>  A = V^2 / (T V - L); a coast needs Ts = V/A <= T/2.
  if (!(T * V > L)) {
    throw TrajectoryError("bang-coast-bang: cruise speed V=" + num(V) + " m/s is too low to cover L=" + num(L) +
                          " m in T=" + num(T) + " s (need V > L/T = " + num(L / T) + ")");
  }
  if (T * V > 2 * L) {
    throw TrajectoryError("bang-coast-bang: cruise speed V=" + num(V) + " m/s is never reached (need V <= 2L/T = " +
                          num(2 * L / T) + ")");
  }
  A_ = V * V / (T * V - L);
  Ts_ = V / A_;
}

void BangCoastBang::evaluate(double t, double& s, double& sd, double& sdd) const {
  // Right-continuous on [0, Ts), [Ts, T - Ts), [T - Ts, T), [T, inf): the motion starts
  // at t = 0 with sigma_ddot(0) = A.
  if (t < 0) {
    s = sd = sdd = 0;
  } else if (t < Ts_) {
    s = 0.5 * A_ * t * t;
    sd = A_ * t;
    sdd = A_;
  } else if (t < T_ - Ts_) {
    s = 0.5 * A_ * Ts_ * Ts_ + V_ * (t - Ts_);
    sd = V_;
    sdd = 0;
  } else if (t < T_) {
    const double r = T_ - t;
    s = L_ - 0.5 * A_ * r * r;
    sd = A_ * r;
    sdd = -A_;
  } else {
    s = L_;
    sd = sdd = 0;
  }
}

Quintic::Quintic(double L, double T) : L_(L), T_(T) {
  if (!(L > 0) || !(T > 0)) throw TrajectoryError("quintic needs L > 0 and T > 0");
}

void Quintic::evaluate(double t, double& s, double& sd, double& sdd) const {
  if (t <= 0 || t >= T_) {
    s = t <= 0 ? 0 : L_;
    sd = sdd = 0;
    return;
  }
  const double u = t / T_;
  s = L_ * u * u * u * (10 - 15 * u + 6 * u * u);
  sd = L_ / T_ * 30 * u * u * (1 - 2 * u + u * u);
  sdd = L_ / (T_ * T_) * 60 * u * (1 - 3 * u + 2 * u * u);
}

LinearPath::LinearPath(const Eigen::VectorXd& Pi, const Eigen::VectorXd& Pf, std::shared_ptr<const TimingLaw> law)
    : Pi_(Pi), Pf_(Pf), law_(std::move(law)) {
  if (Pi.size() != Pf.size()) throw TrajectoryError("path end points differ in dimension");
  const double L = (Pf - Pi).norm();
  if (!(L > 0)) throw TrajectoryError("path end points coincide: Pi = Pf");
  if (std::abs(L - law_->length()) > 1e-12 * (1 + L)) throw TrajectoryError("timing law length differs from |Pf - Pi|");
  t_ = (Pf - Pi) / L;
}

void LinearPath::evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                          Eigen::Ref<Eigen::VectorXd> xdd) const {
  double s, sd, sdd;
  law_->evaluate(t_s, s, sd, sdd);
  x = Pi_ + s * t_;
  xd = sd * t_;
  xdd = sdd * t_;
}

CirclePath::CirclePath(const Eigen::Vector2d& C, double R, double v, bool clockwise)
    : C_(C), R_(R), v_(v), sign_(clockwise ? -1 : 1) {
  if (!(R > 0) || !std::isfinite(R)) throw TrajectoryError("circle: radius must be > 0, got " + num(R));
  if (!(v > 0) || !std::isfinite(v)) throw TrajectoryError("circle: speed must be > 0, got " + num(v));
  if (!C.allFinite()) throw TrajectoryError("circle: centre must be finite");
}

void CirclePath::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                          Eigen::Ref<Eigen::VectorXd> xdd) const {
  const double w = v_ / R_, c = std::cos(w * t), s = std::sin(w * t);
  x[0] = C_[0] + R_ * c;
  x[1] = C_[1] + sign_ * R_ * s;
  xd[0] = -v_ * s;
  xd[1] = sign_ * v_ * c;
  xdd[0] = -v_ * w * c;
  xdd[1] = -sign_ * v_ * w * s;
}

}  // namespace robosim::core
