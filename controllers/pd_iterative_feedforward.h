// PD with iterative feedforward (seed 000 ex. 3, eq. (12)): a learning control over trials.
//   u_j = KP_j e_j + KD_j ė_j + v_j,   e = q_d(t) - q,
// with the feedforward v constant during a trial and updated at its end, where the trial has
// (ideally) settled at q_i:  v_i = v_{i-1} + KL (q_d - q_i),  v_0 given (0 by default).
// The feedforward is the controller's declared memory across trials (core::Controller::memory(), held
// by the simulation, logged as v_<joint>): updateMemory() updates it; the controller keeps no state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/joint_set.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct PdIterativeFeedforwardParams {
  std::vector<std::string> joints;  // one-dof joints, actuated
  Eigen::VectorXd kp;  // (n) [N/m | N m/rad]
  Eigen::VectorXd kd;  // (n) [N s/m | N m s/rad]
  // (n) learning gain KL of the update [N/m | N m/rad]; empty: KL = KP, as in the seed.
  Eigen::VectorXd learning_gain;
  Eigen::VectorXd v0;  // (n) feedforward of the first trial [N | N m]; empty: 0
  std::shared_ptr<const core::Reference> reference;  // q_d(t), dim n; the update uses q_d at the trial's end
};

class PdIterativeFeedforward final : public core::Controller {
 public:
  // Throws core::ConfigError naming inconsistent sizes or non-finite gains.
  explicit PdIterativeFeedforward(PdIterativeFeedforwardParams params);
  std::string name() const override { return "pd_iterative_feedforward"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  void configure(const core::ModelTerms& model) override;
  // e_<joint>
  std::vector<core::SignalSpec> signals() const override;
  // v_<joint>: the feedforward of this trial, learned from the earlier ones (v0 before the first)
  std::vector<core::SignalSpec> memory() const override;
  void initialMemory(Eigen::Ref<Eigen::VectorXd> m0) const override { m0 = p_.v0; }
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;
  // v_{k+1} = v_k + KL (q_d(T) - q_k(T))
  void updateMemory(const core::Observation& last, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> memory) override;

 private:
  PdIterativeFeedforwardParams p_;
  JointSet joints_;
  Eigen::VectorXd qd_, qdd_, qdd2_;
};

}  // namespace robosim::controllers
