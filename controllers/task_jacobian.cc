#include "controllers/task_jacobian.h"

#include <algorithm>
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

double smallestEigenvalue(const Eigen::Matrix<double, 1, 1>& A) { return A(0, 0); }

double smallestEigenvalue(const Eigen::Matrix2d& A) {
  const double tr = A.trace(), det = A.determinant();
  return 0.5 * (tr - std::sqrt(std::max(0.0, tr * tr - 4 * det)));
}

// Trigonometric solution of the characteristic cubic.
double smallestEigenvalue(const Eigen::Matrix3d& A) {
  const double p1 = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
  const double q = A.trace() / 3;
  const double p2 = (A(0, 0) - q) * (A(0, 0) - q) + (A(1, 1) - q) * (A(1, 1) - q) + (A(2, 2) - q) * (A(2, 2) - q) + 2 * p1;
  const double p = std::sqrt(p2 / 6);
  if (p == 0) return q;
  const Eigen::Matrix3d B = (A - q * Eigen::Matrix3d::Identity()) / p;
  const double r = std::clamp(B.determinant() / 2, -1.0, 1.0);
  return q + 2 * p * std::cos(std::acos(r) / 3 + 2 * M_PI / 3);
}

template <int M>
void MinNormInverse::factorFixed() {
  const Eigen::Matrix<double, M, M> A = JJt_;
  sigma_min_ = std::sqrt(std::max(0.0, smallestEigenvalue(A)));
  JJt_inv_ = A.inverse();  // cofactors: exact and cheap at this size
}

bool MinNormInverse::compute(const core::Frame& F, const std::vector<int>& axes, int nv, double min_sv) {
  const int m = static_cast<int>(axes.size());
  J_.resize(m, nv);
  for (int i = 0; i < m; ++i) J_.row(i) = F.J.row(axes[i]);
  JJt_.noalias() = J_ * J_.transpose();
  // The eigenvalues of J J^T are the squared singular values of J.
  switch (m) {
    case 1: factorFixed<1>(); break;
    case 2: factorFixed<2>(); break;
    case 3: factorFixed<3>(); break;
    default:
      eig_.compute(JJt_, Eigen::EigenvaluesOnly);
      sigma_min_ = std::sqrt(std::max(0.0, eig_.eigenvalues()[0]));
      break;
  }
  if (!(sigma_min_ >= min_sv)) return false;
  if (m > 3) ldlt_.compute(JJt_);
  return true;
}

void MinNormInverse::solve(const TaskVector& v, DofVector& out) const {
  TaskVector y(v.size());
  if (v.size() <= 3) y.noalias() = JJt_inv_ * v;
  else y = ldlt_.solve(v);
  out.noalias() = J_.transpose() * y;
}

void MinNormInverse::project(const DofVector& z, DofVector& out) const {
  const TaskVector Jz = J_ * z;
  DofVector back;
  solve(Jz, back);
  out = z - back;
}

KinematicTaskController::KinematicTaskController(std::string who, std::string frame, std::vector<int> task_axes,
                                                 int max_axis, double min_singular_value)
    : who_(std::move(who)), frame_(std::move(frame)), axes_(std::move(task_axes)), min_sv_(min_singular_value) {
  validateTaskAxes(axes_, max_axis, who_);
  m_ = static_cast<int>(axes_.size());
  if (!(min_sv_ > 0)) throw core::ConfigError(who_ + ": min_singular_value must be > 0");
}

void KinematicTaskController::configure(const core::ModelTerms& model) {
  n_ = model.nv();
  if (n_ < m_ || n_ > kMaxDofs) {
    throw core::ConfigError(who_ + " needs m <= n <= " + std::to_string(kMaxDofs) + ": task dimension " +
                            std::to_string(m_) + ", robot nv = " + std::to_string(n_));
  }
  for (int i = 0; i < n_; ++i) {
    if (!model.actuated()[i]) throw core::ConfigError(who_ + " needs every dof actuated; '" + model.dofName(i) + "' is passive");
  }
}

}  // namespace robosim::controllers
