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

}  // namespace robosim::core
