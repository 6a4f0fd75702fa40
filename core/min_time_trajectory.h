// Minimum-time coordinated rest-to-rest joint trajectory under per-joint velocity and
// acceleration bounds (seed 002 ex. 2): each joint alone moves in minimum time with a bang-bang
// (|Δq| <= V^2/A) or bang-coast-bang (|Δq| > V^2/A) acceleration profile; every joint is then
// uniformly time-scaled by k_j = T / T_j to end at the slowest joint's time T, which divides its
// peak velocity by k_j and its acceleration by k_j^2 (so the bounds still hold).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/reference.h"

namespace robosim::core {

class MinTimeJointTrajectory final : public Reference {
 public:
  // Throws TrajectoryError for mismatched sizes, non-positive or non-finite bounds, or no motion.
  MinTimeJointTrajectory(const Eigen::VectorXd& q_i, const Eigen::VectorXd& q_f, const Eigen::VectorXd& v_max,
                         const Eigen::VectorXd& a_max);
  int dim() const override { return static_cast<int>(dq_.size()); }
  void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override;
  std::vector<double> breakpoints() const override;

  double duration() const { return T_; }                   // T = max_j T_j [s]
  const Eigen::VectorXd& jointTimes() const { return Tj_; }  // T_j, each joint alone [s]
  const Eigen::VectorXd& scale() const { return k_; }       // k_j = T / T_j (>= 1)
  bool bangBang(int j) const { return bang_bang_[j]; }
  // After scaling: the ramp time k_j Ta_j [s], peak |velocity| and |acceleration| of joint j.
  double rampTime(int j) const { return k_[j] * Ta_[j]; }
  double peakVelocity(int j) const { return Vp_[j] / k_[j]; }
  double peakAcceleration(int j) const { return A_[j] / (k_[j] * k_[j]); }

 private:
  Eigen::VectorXd qi_, dq_, A_, Vp_, Ta_, Tj_, k_;  // per joint: A, unscaled peak speed and ramp time
  std::vector<bool> bang_bang_;
  double T_ = 0;
};

}  // namespace robosim::core
