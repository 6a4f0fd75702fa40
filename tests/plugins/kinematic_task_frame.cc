// Kinematic control in a rotating task frame (seed 004 ex. 3), written from the exercise's text
// against the installed headers only: joint velocities
//   q' = J^-1 (p'_d + (R K R^T - Omega) e),  e = p_d - p,  Omega = R' R^T,
// so that the task-frame error R^T e decays as e^(-K t), decoupled.
// WRONG_PRINTED_LAW_20: the law as the seed prints it, eq. (20):
//   q' = J^-1 (p'_d + (S(omega) + R^T K R) e),  S = [0 omega; -omega 0],  omega = v / r
// (R and R^T swapped, and the rotation term with the opposite sign: docs/seed-errata.md).
#include <cmath>
#include <memory>
#include <string>

#include "core/errors.h"
#include "core/plugin.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

class MyCircle : public robosim::core::Controller {
 public:
  MyCircle(const robosim::core::PointTask& task, Eigen::Vector2d k) : task_(task), k_(k) {
    for (VectorXd* v : {&pd_, &vd_, &ad_}) v->setZero(2);
    R_.setIdentity(2, 2);
    Omega_.setZero(2, 2);
  }
  std::string name() const override { return "my_circle"; }
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kJointVelocity; }
  robosim::core::ObservationRequest request() const override { return {{task_.frame}, {}, false}; }
  void configure(const robosim::core::ModelTerms& model) override {
    if (model.nv() != 2) throw robosim::core::ConfigError("my_circle needs a robot of 2 dofs");
  }
  void compute(const robosim::core::Observation& obs, const VectorXd&, robosim::core::ControllerOutput& out) override {
    const robosim::core::Frame& f = obs.model->frame(0);
    task_.reference->evaluate(obs.t, pd_, vd_, ad_);
    if (task_.task_frame && !task_.task_frame->evaluate(obs.t, R_, Omega_)) {
      out.failure = "the task frame is undefined (the reference is at rest)";
      return;
    }
    Eigen::Matrix2d J;
    Eigen::Vector2d e;
    for (int i = 0; i < 2; ++i) {
      J.row(i) = f.J.row(task_.axes[i]).head<2>();
      e[i] = pd_[i] - f.p[task_.axes[i]];
    }
    const Eigen::Matrix2d R = R_, Omega = Omega_, K = k_.asDiagonal();
#ifdef WRONG_PRINTED_LAW_20
    const double omega = std::abs(Omega(1, 0));
    Eigen::Matrix2d S;
    S << 0, omega, -omega, 0;
    const Eigen::Matrix2d gain = S + R.transpose() * K * R;
#else
    const Eigen::Matrix2d gain = R * K * R.transpose() - Omega;
#endif
    const Eigen::Vector2d v = Eigen::Vector2d(vd_) + gain * e;
    if (std::abs(J.determinant()) < 1e-9) {
      out.failure = "the Jacobian is singular";
      return;
    }
    out.command.value.head<2>() = J.inverse() * v;
  }

 private:
  robosim::core::PointTask task_;
  Eigen::Vector2d k_;
  VectorXd pd_, vd_, ad_;
  MatrixXd R_, Omega_;
};

robosim::core::ControllerPlugin describe() {
  using robosim::core::ParamSpec;
  return {"my_circle", "1.0", "kinematic tracking in a rotating task frame, re-implemented outside robosim",
          {ParamSpec::vector("k", {10}, "1/s", "gain along each task-frame axis").anySize()},
          [](const robosim::core::Task& task, const robosim::core::ParamSet& p) -> std::unique_ptr<robosim::core::Controller> {
            if (!task.point || task.point->axes.size() != 2) throw robosim::core::ConfigError("my_circle needs a planar point task");
            const VectorXd k = p.vector("k");
            if (k.size() != 1 && k.size() != 2) throw robosim::core::ConfigError("my_circle: k needs 1 or 2 values");
            return std::make_unique<MyCircle>(*task.point, k.size() == 1 ? Eigen::Vector2d::Constant(k[0]) : Eigen::Vector2d(k));
          },
          "kinematic_task_frame"};
}

}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
