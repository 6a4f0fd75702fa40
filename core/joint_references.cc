#include "core/joint_references.h"

#include <cmath>
#include <string>

#include "core/trajectory.h"

namespace robosim::core {

SinusoidReference::SinusoidReference(Eigen::VectorXd offset, std::vector<Term> terms)
    : offset_(std::move(offset)), terms_(std::move(terms)) {
  if (!offset_.allFinite()) throw TrajectoryError("sinusoid reference: offset must be finite");
  for (const Term& k : terms_) {
    if (k.coordinate < 0 || k.coordinate >= offset_.size()) {
      throw TrajectoryError("sinusoid reference: coordinate " + std::to_string(k.coordinate) + " outside 0.." +
                            std::to_string(offset_.size() - 1));
    }
    if (!std::isfinite(k.amplitude) || !std::isfinite(k.omega_rad_s) || !std::isfinite(k.phase_rad)) {
      throw TrajectoryError("sinusoid reference: amplitude, frequency and phase must be finite");
    }
  }
}

void SinusoidReference::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                                 Eigen::Ref<Eigen::VectorXd> xdd) const {
  x = offset_;
  xd.setZero();
  xdd.setZero();
  for (const Term& k : terms_) {
    const double a = k.omega_rad_s * t + k.phase_rad, s = std::sin(a), c = std::cos(a);
    x[k.coordinate] += k.amplitude * s;
    xd[k.coordinate] += k.amplitude * k.omega_rad_s * c;
    xdd[k.coordinate] -= k.amplitude * k.omega_rad_s * k.omega_rad_s * s;
  }
}

BlendedVelocityReference::BlendedVelocityReference(Eigen::VectorXd v_first, Eigen::VectorXd v_second, double t_switch,
                                                   double t_blend, Eigen::VectorXd x_start)
    : v1_(std::move(v_first)), v2_(std::move(v_second)), x0_(std::move(x_start)), ts_(t_switch), tb_(t_blend) {
  if (v1_.size() != v2_.size() || v1_.size() == 0) throw TrajectoryError("blended velocity: both velocities need the same size");
  if (x0_.size() == 0) x0_ = Eigen::VectorXd::Zero(v1_.size());
  if (x0_.size() != v1_.size() || !x0_.allFinite()) throw TrajectoryError("blended velocity: the start needs the velocities' size, finite");
  if (!v1_.allFinite() || !v2_.allFinite()) throw TrajectoryError("blended velocity: velocities must be finite");
  if (!(t_switch >= 0) || !std::isfinite(t_switch)) throw TrajectoryError("blended velocity: t_switch must be >= 0");
  if (!(t_blend > 0) || !std::isfinite(t_blend)) throw TrajectoryError("blended velocity: t_blend must be > 0");
}

void BlendedVelocityReference::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                                        Eigen::Ref<Eigen::VectorXd> xdd) const {
  // s(u) = 6u^5 - 15u^4 + 10u^3 on u = (t - ts)/tb in [0, 1]; its integral u^6 - 3u^5 + 2.5u^4 (1/2 at u = 1).
  double s = 0, sd = 0, integral = 0;
  if (t >= ts_ + tb_) {
    s = 1;
    integral = 0.5 * tb_ + (t - ts_ - tb_);
  } else if (t > ts_) {
    const double u = (t - ts_) / tb_, u2 = u * u, u3 = u2 * u;
    s = u3 * (10 - 15 * u + 6 * u2);
    sd = 30 * u2 * (1 - 2 * u + u2) / tb_;
    integral = tb_ * u2 * u2 * (2.5 - 3 * u + u2);
  }
  x = x0_ + v1_ * t + (v2_ - v1_) * integral;
  xd = v1_ + (v2_ - v1_) * s;
  xdd = (v2_ - v1_) * sd;
}

}  // namespace robosim::core
