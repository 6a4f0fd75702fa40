// Scenario nao_left_arm (seed 002 ex. 1): the NAO's left arm (four joints, NAO senses) with DH
// frames assigned so that each z_{i-1} is its joint's positive axis; the DH table and torso->frame 0
// transform against the MJCF built from the technical sheet, the stretched-forward pose and its
// hand-base position; then a quintic joint motion from a rest pose to the stretched pose, as near as
// the datasheet's LElbowRoll range allows (it stops 2 degrees short of straight).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/errors.h"
#include "core/mujoco_handles.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/nao_left_arm.h"

namespace robosim::scenarios {
namespace {

namespace nao = reference::nao_left_arm;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Eigen::VectorXd;

// The joints, in NAO's order; the log names its columns after them.
const std::vector<std::string> kJoints = {"LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll"};
const std::vector<std::string>& kColumns = kJoints;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class NaoLeftArmAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const NaoLeftArmAssessment>& /*self: no column needs it*/, const Setup& s) {
    s.requireJoints({{kJoints[0], mjJNT_HINGE}, {kJoints[1], mjJNT_HINGE}, {kJoints[2], mjJNT_HINGE}, {kJoints[3], mjJNT_HINGE}});
    const ParamSet& p = s.params;
    q0_ = p.vector("q0"), target_ = p.vector("q_target"), T_ = p.number("T");
    if (target_.size() != 4) throw ParamError("q_target needs 4 entries (LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll)");
    for (int j = 0; j < 4; ++j) {
      const int id = mj_name2id(s.plant, mjOBJ_JOINT, kJoints[j].c_str());
      const double lo = s.plant->jnt_range[2 * id], hi = s.plant->jnt_range[2 * id + 1];
      if (!(target_[j] >= lo && target_[j] <= hi)) {
        char msg[256];
        std::snprintf(msg, sizeof(msg), "q_target puts %s at %g, outside its range [%g, %g]", kJoints[j].c_str(), target_[j], lo, hi);
        throw ParamError(msg);
      }
    }
    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    plan.task.joints = kJoints;
    const double len = (target_ - q0_).norm();
    std::shared_ptr<const core::Reference> reference;
    if (len > 0) {
      reference = std::make_shared<core::LinearPath>(q0_, target_, std::make_shared<core::Quintic>(len, T_));
    } else {
      reference = std::make_shared<core::LinearPath>(q0_, q0_ + Vector4d(1e-9, 0, 0, 0), std::make_shared<core::Quintic>(1e-9, T_));
    }
    plan.task.joint_reference = reference;
    // The planned joint angles, from the task's quintic itself (not a law's signals): what the
    // tracking check and the plots compare the plant's joints with.
    for (int j = 0; j < 4; ++j) {
      plan.derived.push_back(closedFormColumn(kColumns[j] + "_ref", "rad", [reference, j](double t, int) {
        Eigen::VectorXd x(4), xd(4), xdd(4);
        reference->evaluate(t, x, xd, xdd);
        return x[j];
      }));
    }
    plan.controller = {"joint_velocity_tracking"};
    plan.controller.set("k", p.number("k"));
    plan.traced = {"hand_base", "LElbow"};
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    const auto table = nao::dhTable();
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& link : table) {
      rows.push_back({{"alpha", link.row.alpha}, {"a", link.row.a}, {"d", link.row.d}, {"theta_offset", link.row.theta}});
    }
    r.value("dh_table", rows);
    const Matrix4d T0 = nao::torsoToFrame0();
    r.value("T_torso_0", VectorXd(Eigen::Map<const VectorXd>(Eigen::Matrix<double, 4, 4, Eigen::RowMajor>(T0).data(), 16)));
    Vector4d q_dh_stretch;
    for (int i = 0; i < 4; ++i) q_dh_stretch[i] = table[i].row.theta;  // NAO angles 0
    r.value("q_stretch", q_dh_stretch);
    r.value("q_stretch_nao", Vector4d::Zero());

    const mjModel* m = run.plant();
    mjData* d = mj_makeData(m);
    const core::DataPtr guard(d);
    // The hand base is a site of the MJCF and a body (link) of the URDF twin.
    const int hand_site = mj_name2id(m, mjOBJ_SITE, "hand_base"), hand_body = mj_name2id(m, mjOBJ_BODY, "hand_base");
    if (hand_site < 0 && hand_body < 0) throw core::ModelError("the plant has no site or body 'hand_base'");
    const auto handPos = [&]() {
      return hand_site >= 0 ? Vector3d(d->site_xpos + 3 * hand_site) : Vector3d(d->xpos + 3 * hand_body);
    };
    const auto pose = [&](const Vector4d& q) {
      for (int j = 0; j < 4; ++j) d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, kJoints[j].c_str())]] = q[j];
      mj_kinematics(m, d);
    };
    // The DH chain against MuJoCo: hand-base position, and z_{i-1} against each joint's positive axis.
    std::mt19937 rng(2);
    double pos_err = 0, axis_err = 0;
    for (int k = 0; k < 200; ++k) {
      Vector4d q;
      for (int j = 0; j < 4; ++j) {
        const int id = mj_name2id(m, mjOBJ_JOINT, kJoints[j].c_str());
        q[j] = std::uniform_real_distribution<double>(m->jnt_range[2 * id], m->jnt_range[2 * id + 1])(rng);
      }
      pose(q);
      const auto frames = reference::dhFrames(table, q);
      pos_err = std::max(pos_err, ((T0 * frames.back()).topRightCorner<3, 1>() - handPos()).cwiseAbs().maxCoeff());
      for (int j = 0; j < 4; ++j) {
        const Matrix4d F = j == 0 ? T0 : Matrix4d(T0 * frames[j - 1]);
        const int id = mj_name2id(m, mjOBJ_JOINT, kJoints[j].c_str());
        axis_err = std::max(axis_err, (F.block<3, 1>(0, 2) - Vector3d(d->xaxis + 3 * id)).cwiseAbs().maxCoeff());
        axis_err = std::max(axis_err, (F.topRightCorner<3, 1>() - Vector3d(d->xanchor + 3 * id)).cross(Vector3d(d->xaxis + 3 * id)).norm());
      }
    }
    r.value("dh_vs_model_max_err", pos_err);
    r.check("dh_hand_base", 0.0, pos_err, 1e-12,
            "T_torso_0 * DH chain (q + offsets) vs the MJCF's hand_base site, 200 random poses within the limits (max |entry| [m])");
    r.check("dh_joint_axes", 0.0, axis_err, 1e-12,
            "z_{i-1} of the DH frames equals each joint's positive axis in MuJoCo (and passes through its anchor): "
            "the DH senses are NAO's");
    // The stretched pose from the sheet's lengths: forward UpperArm + LowerArm, left ShoulderOffsetY + ElbowOffsetY, up ShoulderOffsetZ.
    const nao::Lengths l;
    const Vector3d hand_sheet(l.upper_arm + l.lower_arm, l.shoulder_offset_y + l.elbow_offset_y, l.shoulder_offset_z);
    const Vector3d hand_dh = nao::handBase(Vector4d::Zero()).topRightCorner<3, 1>();
    pose(Vector4d::Zero());
    r.value("hand_stretch", hand_dh);
    r.check("hand_stretch", hand_sheet, hand_dh, 1e-12, "(UpperArmLength + LowerArmLength, ShoulderOffsetY + ElbowOffsetY, ShoulderOffsetZ) of the sheet vs the DH chain at q_stretch");
    r.check("hand_stretch_model", hand_sheet, handPos(), 1e-12, "the sheet's sums vs MuJoCo's hand_base at NAO angles 0");

    // The motion: reaches the target within the limits, on the planned quintic.
    const Vector4d q_end = run.last().get(kColumns);
    r.value("q_final", q_end);
    if (run.last().t() < T_) {
      r.skip("q_final", "the run ends at " + core::shortNumber(run.last().t()) + " s, before the motion's end T = " + core::shortNumber(T_) + " s");
    } else {
      r.compareIdealVelocity(run, "q_final", target_, [](const Run& x) { return VectorXd(x.last().get(kColumns)); }, 1e-9,
                             "q_target: the quintic ends at rest there at T");
    }
    r.compareIdealVelocity(run, "tracking", VectorXd::Zero(1), [](const Run& x) {
      double e = 0;
      for (const auto& j : kColumns) {
        const auto q = x.series(j), qd = x.series(j + "_ref");
        for (size_t k = 0; k < q.size(); ++k) e = std::max(e, std::abs(q[k] - qd[k]));
      }
      return VectorXd::Constant(1, e);
    }, 1e-9, "max |q - q_d| from the matched start q0: the joints follow the quintic exactly");
    const auto margin = [m](const Run& x) {
      double v = INFINITY;
      for (int j = 0; j < 4; ++j) {
        const int id = mj_name2id(m, mjOBJ_JOINT, kJoints[j].c_str());
        for (double q : x.series(kColumns[j])) v = std::min({v, q - m->jnt_range[2 * id], m->jnt_range[2 * id + 1] - q});
      }
      return v;
    };
    r.value("min_limit_margin", margin(run));
    r.compareIdealVelocity(run, "limits_respected", VectorXd::Zero(1),
                           [margin](const Run& x) { return VectorXd::Constant(1, std::max(0.0, -margin(x))); }, 1e-12,
                           "every joint inside its datasheet range over the run (a straight joint-space path between "
                           "poses inside the box): the excess beyond a limit, 0",
                           (target_ - q0_).lpNorm<Eigen::Infinity>());  // the motion's largest joint travel
    pose(target_);
    const Vector3d hand_end = handPos();
    r.value("hand_final", run.last().get({"hand_base_x", "hand_base_y", "hand_base_z"}));
    r.value("hand_gap_to_stretch", (hand_end - hand_sheet).norm());
    // The stretched pose (NAO angles 0) may lie outside the model's ranges (the datasheet's LElbowRoll
    // ends at -0.0349 rad): say how far the target leaves the hand from it.
    bool stretch_outside = false;
    for (int j = 0; j < 4; ++j) {
      const int id = mj_name2id(m, mjOBJ_JOINT, kJoints[j].c_str());
      stretch_outside |= m->jnt_limited[id] && (m->jnt_range[2 * id] > 0 || m->jnt_range[2 * id + 1] < 0);
    }
    if (stretch_outside) {
      char msg[240];
      std::snprintf(msg, sizeof(msg),
                    "the stretched pose (NAO angles 0) lies outside the model's joint ranges (LElbowRoll ends short of "
                    "straight): the target pose puts the hand %.3g mm from the stretched hand position",
                    1e3 * (hand_end - hand_sheet).norm());
      r.note(msg);
    }
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    v.trace = "hand_base";
    v.trace_width_m = 0.004;
    v.marker_radius_m = 0.006;
    v.keep_in_view = {"hand_base", "LElbow"};
    v.frame_points = {Vector3d(0, 0, -0.07), Vector3d(0, 0, 0.11)};
    v.hud = {{"ShoulderPitch", "LShoulderPitch"}, {"ShoulderRoll", "LShoulderRoll"}, {"ElbowYaw", "LElbowYaw"},
             {"ElbowRoll", "LElbowRoll"}};
    v.view = View::kObliqueLeft;
    v.plots = {
        {"joints.png", "Joint angles (NAO senses) from rest to the stretched pose", "q [rad]",
         {{"ShoulderPitch", "LShoulderPitch", kMeasured, 0}, {"ShoulderRoll", "LShoulderRoll", kMeasured, 1},
          {"ElbowYaw", "LElbowYaw", kMeasured, 2}, {"ElbowRoll", "LElbowRoll", kMeasured, 3},
          {"planned", "LShoulderPitch_ref", kDesired, 0}, {"", "LShoulderRoll_ref", kDesired, 1},
          {"", "LElbowYaw_ref", kDesired, 2}, {"", "LElbowRoll_ref", kDesired, 3}}},
        {"hand_position.png", "Hand base in the torso frame", "position [m]",
         {{"x (forward)", "hand_base_x", kMeasured, 0}, {"y (left)", "hand_base_y", kMeasured, 1},
          {"z (up)", "hand_base_z", kMeasured, 2}}},
    };
    return v;
  }

 private:
  VectorXd q0_, target_;
  double T_ = 2;
};

class NaoLeftArm final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"nao_left_arm", "002 ex. 1", "NAO left arm, 4 dof", "models/nao_left_arm.xml", "plant",
            "NAO left arm: the DH frames and torso transform derived from the technical sheet against the MJCF,\n"
            "the arm stretched forward (DH q = (0, pi/2, 0, -pi/2), NAO angles 0) and its hand-base position, and a\n"
            "quintic joint motion from the rest pose q0 to the stretched pose within the datasheet's joint limits.",
            2.5, 1e-3, {1.4, 0.3, -1.2, -0.5}, {0, 0, 0, 0}, true, 1, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::vector("q_target", {0, 0, 0, -0.035}, "rad",
                          "end pose (NAO angles): the stretched pose 0 with LElbowRoll just inside its limit -0.0349"),
        ParamSpec::number("T", 2, "s", "motion time (quintic, rest to rest)").positive(),
        ParamSpec::number("k", 5, "1/s", "joint tracking gain of q' = q'_d + k (q_d - q)").nonNegative(),
    };
  }

  Plan plan(const Setup& s) const override { return planWith<NaoLeftArmAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeNaoLeftArm() { return std::make_unique<NaoLeftArm>(); }

}  // namespace robosim::scenarios
