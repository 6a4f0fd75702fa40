// The controller plug-in interface: observe (t, q, qd, model terms) -> command.
#pragma once

#include <string>

#include <Eigen/Dense>

#include "sim/model_terms.h"

namespace robosim::controllers {

enum class CommandKind { kTorque, kJointVelocity };

struct Command {
  CommandKind kind = CommandKind::kTorque;
  // (nv) joint torque/force [N m | N], or joint velocity [rad/s | m/s].
  Eigen::VectorXd value;
  // Non-null when the controller cannot act (e.g. a singular Jacobian): a static
  // string, so that compute() need not allocate. The simulation stops with exit code 3.
  const char* failure = nullptr;
};

struct Observation {
  double t = 0;           // time [s]
  Eigen::VectorXd q;      // (nq) joint positions
  Eigen::VectorXd qd;     // (nv) joint velocities
  // Terms of the *controller model* at (q, qd): the plant's own model unless the
  // scenario set another one (nominal, or deliberately wrong parameters).
  const sim::ModelTerms* terms = nullptr;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual CommandKind commandKind() const = 0;
  // Called once before the first compute; may allocate.
  virtual void reset(const Observation& first) = 0;
  // Called at every control evaluation; must not allocate. Writes cmd.value (size nv).
  virtual void compute(const Observation& obs, Command& cmd) = 0;
  // Between iterations of iterative schemes (ILC).
  virtual void endEpisode() {}
};

}  // namespace robosim::controllers
