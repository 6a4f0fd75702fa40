// Cartesian reference trajectories: rest-to-rest timing laws sigma(t) on a path, and the
// straight path from Pi to Pf.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "core/reference.h"

namespace robosim::core {

// Invalid trajectory data from the user (exit code 2 in scenarios).
class TrajectoryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Rest-to-rest timing law sigma(t) in [0, L] over [0, T]; held at the ends outside.
class TimingLaw {
 public:
  virtual ~TimingLaw() = default;
  // sigma [m], sigma_dot [m/s], sigma_ddot [m/s^2] at time t_s.
  virtual void evaluate(double t_s, double& s, double& sd, double& sdd) const = 0;
  virtual double duration() const = 0;  // T [s]
  virtual double length() const = 0;    // L [m]
  // Times where sigma_ddot jumps.
  virtual std::vector<double> breakpoints() const { return {duration()}; }
};

// Symmetric bang-coast-bang acceleration (trapezoidal velocity) with cruise speed V.
// A = V^2 / (T V - L), Ts = V / A; needs L < T V <= 2 L for a coast phase to exist.
class BangCoastBang final : public TimingLaw {
 public:
  BangCoastBang(double L_m, double V_mps, double T_s);
  void evaluate(double t_s, double& s, double& sd, double& sdd) const override;
  double duration() const override { return T_; }
  double length() const override { return L_; }
  std::vector<double> breakpoints() const override { return {Ts_, T_ - Ts_, T_}; }
  double acceleration() const { return A_; }  // A [m/s^2]
  double rampTime() const { return Ts_; }     // Ts [s]
  double cruiseSpeed() const { return V_; }   // V [m/s]

 private:
  double L_, V_, T_, A_, Ts_;
};

// Quintic rest-to-rest law sigma = L (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T.
class Quintic final : public TimingLaw {
 public:
  Quintic(double L_m, double T_s);
  void evaluate(double t_s, double& s, double& sd, double& sdd) const override;
  double duration() const override { return T_; }
  double length() const override { return L_; }

 private:
  double L_, T_;
};

// Straight segment from Pi to Pf traversed with a timing law on its arc length.
class LinearPath final : public Reference {
 public:
  // Pi, Pf: end points (any dimension); the timing law's length must equal |Pf - Pi|.
  LinearPath(const Eigen::VectorXd& Pi, const Eigen::VectorXd& Pf, std::shared_ptr<const TimingLaw> law);
  int dim() const override { return static_cast<int>(Pi_.size()); }
  void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override;
  const Eigen::VectorXd& start() const { return Pi_; }
  const Eigen::VectorXd& end() const { return Pf_; }
  const Eigen::VectorXd& tangent() const { return t_; }  // unit direction (Pf - Pi) / L
  const TimingLaw& law() const { return *law_; }
  std::vector<double> breakpoints() const override { return law_->breakpoints(); }

 private:
  Eigen::VectorXd Pi_, Pf_, t_;
  std::shared_ptr<const TimingLaw> law_;
};

// Circle of radius R about C traversed at constant speed v from C + (R, 0), clockwise or counter-
// clockwise: p(t) = C + R (cos(s/R), -+sin(s/R)), s = v t.
class CirclePath final : public Reference {
 public:
  // Throws TrajectoryError unless R > 0, v > 0 (finite) and C is planar.
  CirclePath(const Eigen::Vector2d& C, double R_m, double v_mps, bool clockwise);
  int dim() const override { return 2; }
  void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const override;

 private:
  Eigen::Vector2d C_;
  double R_, v_, sign_;
};

}  // namespace robosim::core
