// Joint-space references: a constant set point, and a sum of sinusoids per coordinate
// (smooth, with analytic derivatives: the persistent excitation of adaptive control).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/reference.h"

namespace robosim::core {

// x_d(t) = x for all t.
class ConstantReference final : public Reference {
 public:
  explicit ConstantReference(Eigen::VectorXd x) : x_(std::move(x)) {}
  int dim() const override { return static_cast<int>(x_.size()); }
  void evaluate(double, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override {
    x = x_;
    xd.setZero();
    xdd.setZero();
  }

 private:
  Eigen::VectorXd x_;
};

// x_d,i(t) = offset_i + sum_k amplitude_ik sin(omega_ik t + phase_ik).
class SinusoidReference final : public Reference {
 public:
  struct Term {
    int coordinate;       // i
    double amplitude;     // [unit of x_i]
    double omega_rad_s;   // [rad/s]
    double phase_rad;     // [rad]
  };
  // Throws TrajectoryError for a coordinate outside offset's size or a non-finite term.
  SinusoidReference(Eigen::VectorXd offset, std::vector<Term> terms);
  int dim() const override { return static_cast<int>(offset_.size()); }
  void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override;
  const std::vector<Term>& terms() const { return terms_; }

 private:
  Eigen::VectorXd offset_;
  std::vector<Term> terms_;
};

// A velocity that switches smoothly from v_first to v_second: x_d' = v_first (1 - s) + v_second s,
// s a quintic blend from 0 to 1 over [t_switch, t_switch + t_blend] (so x_d'' is continuous),
// x_d(0) = x_start (zero if not given: a displacement). A motion in two phases (realize one
// velocity, then another) with no jump.
class BlendedVelocityReference final : public Reference {
 public:
  // Throws TrajectoryError for different sizes, t_switch < 0 or t_blend <= 0.
  BlendedVelocityReference(Eigen::VectorXd v_first, Eigen::VectorXd v_second, double t_switch_s, double t_blend_s,
                           Eigen::VectorXd x_start = Eigen::VectorXd());
  int dim() const override { return static_cast<int>(v1_.size()); }
  void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override;
  double switchTime() const { return ts_; }
  double blendEnd() const { return ts_ + tb_; }

 private:
  Eigen::VectorXd v1_, v2_, x0_;
  double ts_, tb_;
};

}  // namespace robosim::core
