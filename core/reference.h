// A desired trajectory x_d(t) with its first two derivatives: what a tracking controller follows.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace robosim::core {

class Reference {
 public:
  virtual ~Reference() = default;
  virtual int dim() const = 0;
  // Writes x_d, xd_d, xdd_d (each dim()) at t_s. Allocates nothing.
  virtual void evaluate(double t_s, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                        Eigen::Ref<Eigen::VectorXd> xdd) const = 0;
  // Times [s] where xdd_d jumps: the simulation steps onto them so that RK4 keeps its order.
  virtual std::vector<double> breakpoints() const { return {}; }
};

}  // namespace robosim::core
