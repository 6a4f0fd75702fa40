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

}  // namespace robosim::core
