#include "controllers/task_jacobian.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

void validateTaskAxes(const std::vector<int>& axes, int max_axis, const std::string& who) {
  if (axes.empty() || static_cast<int>(axes.size()) > max_axis + 1) {
    throw core::ConfigError(who + ": task_axes must name 1 to " + std::to_string(max_axis + 1) + " axes, got " +
                            std::to_string(axes.size()));
  }
  for (size_t i = 0; i < axes.size(); ++i) {
    if (axes[i] < 0 || axes[i] > max_axis) {
      throw core::ConfigError(who + ": task axis " + std::to_string(axes[i]) + " is outside 0.." + std::to_string(max_axis));
    }
    for (size_t k = 0; k < i; ++k) {
      if (axes[k] == axes[i]) throw core::ConfigError(who + ": task axis " + std::to_string(axes[i]) + " repeated");
    }
  }
}

const char* taskAxisName(int axis) {
  static const char* names[6] = {"x", "y", "z", "wx", "wy", "wz"};
  return names[axis];
}

bool MinNormInverse::compute(const core::Frame& F, const std::vector<int>& axes, int nv, double min_sv) {
  const int m = static_cast<int>(axes.size());
  J_.resize(m, nv);
  for (int i = 0; i < m; ++i) J_.row(i) = F.J.row(axes[i]);
  JJt_.noalias() = J_ * J_.transpose();
  // The eigenvalues of J J^T are the squared singular values of J.
  eig_.compute(JJt_, Eigen::EigenvaluesOnly);
  sigma_min_ = std::sqrt(std::max(0.0, eig_.eigenvalues()[0]));
  if (!(sigma_min_ >= min_sv)) return false;
  ldlt_.compute(JJt_);
  return true;
}

void MinNormInverse::solve(const TaskVector& v, DofVector& out) const {
  const TaskVector y = ldlt_.solve(v);
  out.noalias() = J_.transpose() * y;
}

void MinNormInverse::project(const DofVector& z, DofVector& out) const {
  const TaskVector Jz = J_ * z;
  DofVector back;
  solve(Jz, back);
  out = z - back;
}

}  // namespace robosim::controllers
