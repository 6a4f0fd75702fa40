// Task-frame feedback linearization (seed 000 ex. 2), written from the exercise's text against the
// installed headers only:
//   u = M J^-1 (R a - J'q') + c + g,   a = R^T p''_d + KD R^T (p'_d - p') + KP R^T (p_d - p),
// so that each task-frame error obeys e'' + kd e' + kp e = 0, decoupled.
// WRONG_DECOUPLING_SIGN: the task-frame acceleration is mapped back with R^T instead of R — the
// frame's angle with its sign flipped — so the tangent and normal errors are no longer decoupled.
#include <memory>
#include <string>

#include "core/errors.h"
#include "core/plugin.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A planar task (two axes, two dofs, as in the exercise): fixed-size arithmetic, no allocation.
class MyTaskFrameFL : public robosim::core::Controller {
 public:
  MyTaskFrameFL(const robosim::core::PointTask& task, Eigen::Vector2d kp, Eigen::Vector2d kd) : task_(task), kp_(kp), kd_(kd) {
    MatrixXd R = MatrixXd::Identity(2, 2), omega(2, 2);
    if (task_.task_frame) task_.task_frame->evaluate(0, R, omega);  // the exercise's frame is fixed
    R_ = R;
    for (auto* v : {&pd_, &vd_, &ad_}) v->setZero(2);
  }
  std::string name() const override { return "my_fl"; }
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kTorque; }
  robosim::core::ObservationRequest request() const override { return {{task_.frame}, {}, false}; }
  void configure(const robosim::core::ModelTerms& model) override {
    if (model.nv() != 2) throw robosim::core::ConfigError("my_fl needs a robot of 2 dofs, got " + std::to_string(model.nv()));
  }
  void compute(const robosim::core::Observation& obs, const VectorXd&, robosim::core::ControllerOutput& out) override {
    const robosim::core::Frame& f = obs.model->frame(0);
    task_.reference->evaluate(obs.t, pd_, vd_, ad_);
    Eigen::Matrix2d J;
    Eigen::Vector2d p, jdqd;
    for (int i = 0; i < 2; ++i) {
      p[i] = f.p[task_.axes[i]];
      jdqd[i] = f.Jdot_qd[task_.axes[i]];
      J.row(i) = f.J.row(task_.axes[i]).head<2>();
    }
    const Eigen::Vector2d qd = obs.qd.head<2>(), pd = pd_, vd = vd_, ad = ad_;
    const Eigen::Vector2d a = R_.transpose() * ad + kd_.cwiseProduct(R_.transpose() * (vd - J * qd)) +
                              kp_.cwiseProduct(R_.transpose() * (pd - p));
#ifdef WRONG_DECOUPLING_SIGN
    const Eigen::Vector2d x = R_.transpose() * a - jdqd;
#else
    const Eigen::Vector2d x = R_ * a - jdqd;
#endif
    const Eigen::Matrix2d M = obs.model->M().topLeftCorner<2, 2>();
    out.command.value.head<2>() = M * J.inverse() * x + obs.model->bias().head<2>() - obs.model->passive().head<2>();
  }

 private:
  robosim::core::PointTask task_;
  Eigen::Vector2d kp_, kd_;
  Eigen::Matrix2d R_;
  VectorXd pd_, vd_, ad_;
};

VectorXd perAxis(const robosim::core::ParamSet& p, const std::string& key, int n) {
  const VectorXd v = p.vector(key);
  if (v.size() == 1) return VectorXd::Constant(n, v[0]);
  if (v.size() != n) throw robosim::core::ConfigError("my_fl: " + key + " needs 1 or " + std::to_string(n) + " values");
  return v;
}

robosim::core::ControllerPlugin describe() {
  using robosim::core::ParamSpec;
  return {"my_fl", "1.0", "task-frame feedback linearization, re-implemented outside robosim",
          {ParamSpec::vector("kp", {25}, "1/s^2", "proportional gain along each task-frame axis").anySize(),
           ParamSpec::vector("kd", {10}, "1/s", "derivative gain along each task-frame axis").anySize()},
          [](const robosim::core::Task& task, const robosim::core::ParamSet& p) -> std::unique_ptr<robosim::core::Controller> {
            if (!task.point) throw robosim::core::ConfigError("my_fl needs a point to move in task space");
            if (task.point->axes.size() != 2) throw robosim::core::ConfigError("my_fl is written for a planar task (2 axes)");
            return std::make_unique<MyTaskFrameFL>(*task.point, perAxis(p, "kp", 2), perAxis(p, "kd", 2));
          },
          "task_frame_fl"};
}

}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
