#include "core/min_time_trajectory.h"

#include <cmath>
#include <string>

#include "core/trajectory.h"

namespace robosim::core {

MinTimeJointTrajectory::MinTimeJointTrajectory(const Eigen::VectorXd& q_i, const Eigen::VectorXd& q_f,
                                               const Eigen::VectorXd& v_max, const Eigen::VectorXd& a_max)
    : qi_(q_i), dq_(q_f - q_i) {
  const Eigen::Index n = q_i.size();
  if (n == 0 || q_f.size() != n || v_max.size() != n || a_max.size() != n) {
    throw TrajectoryError("min-time trajectory: q_i, q_f, V_max, A_max need one entry per joint (" + std::to_string(n) +
                          ", " + std::to_string(q_f.size()) + ", " + std::to_string(v_max.size()) + ", " +
                          std::to_string(a_max.size()) + ")");
  }
  if (!q_i.allFinite() || !q_f.allFinite()) throw TrajectoryError("min-time trajectory: end points must be finite");
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!(v_max[j] > 0) || !(a_max[j] > 0) || !std::isfinite(v_max[j]) || !std::isfinite(a_max[j])) {
      throw TrajectoryError("min-time trajectory: bounds of joint " + std::to_string(j + 1) + " must be finite and > 0");
    }
  }
  A_ = a_max;
  Vp_.resize(n), Ta_.resize(n), Tj_.resize(n), k_.resize(n);
  bang_bang_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double L = std::abs(dq_[j]), V = v_max[j], A = a_max[j];
    bang_bang_[j] = L <= V * V / A;  // the speed bound is never reached
    if (bang_bang_[j]) {
      Ta_[j] = std::sqrt(L / A);
      Tj_[j] = 2 * Ta_[j];
      Vp_[j] = A * Ta_[j];
    } else {
      Ta_[j] = V / A;
      Tj_[j] = L / V + V / A;
      Vp_[j] = V;
    }
  }
  T_ = Tj_.maxCoeff();
  if (!(T_ > 0)) throw TrajectoryError("min-time trajectory: q_i = q_f, nothing to move");
  for (Eigen::Index j = 0; j < n; ++j) k_[j] = Tj_[j] > 0 ? T_ / Tj_[j] : 1;
}

void MinTimeJointTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                                      Eigen::Ref<Eigen::VectorXd> xdd) const {
  for (Eigen::Index j = 0; j < dq_.size(); ++j) {
    // The joint's own minimum-time profile at the scaled time tau = t / k.
    const double k = k_[j], tau = t / k, sign = dq_[j] < 0 ? -1 : 1, L = std::abs(dq_[j]);
    const double A = A_[j], Ta = Ta_[j], Tj = Tj_[j];
    double s, sd, sdd;
    if (Tj == 0 || tau >= Tj) {
      s = L, sd = 0, sdd = 0;
    } else if (tau <= 0) {
      s = 0, sd = 0, sdd = 0;
    } else if (tau < Ta) {
      s = 0.5 * A * tau * tau, sd = A * tau, sdd = A;
    } else if (tau < Tj - Ta) {
      s = 0.5 * A * Ta * Ta + Vp_[j] * (tau - Ta), sd = Vp_[j], sdd = 0;
    } else {
      const double r = Tj - tau;
      s = L - 0.5 * A * r * r, sd = A * r, sdd = -A;
    }
    x[j] = qi_[j] + sign * s;
    xd[j] = sign * sd / k;
    xdd[j] = sign * sdd / (k * k);
  }
}

std::vector<double> MinTimeJointTrajectory::breakpoints() const {
  std::vector<double> b;
  for (Eigen::Index j = 0; j < dq_.size(); ++j) {
    if (Tj_[j] == 0) continue;
    b.push_back(k_[j] * Ta_[j]);
    if (!bang_bang_[j]) b.push_back(k_[j] * (Tj_[j] - Ta_[j]));
  }
  b.push_back(T_);
  return b;
}

}  // namespace robosim::core
