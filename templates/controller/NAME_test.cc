// The law against its formula on an installed model, the mass-pulley (what robosim's own tests do
// for its controllers): at a state away from the set point, u = KP e + KD e' + KI z and z' = e.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "@NAME@.h"
#include "core/joint_references.h"

namespace {

TEST(@CLASS@, CommandsThePidLawAndIntegratesTheError) {
  char error[512] = "";
  mjModel* m = mj_loadXML(ROBOSIM_MODELS_DIR "/mass_pulley_rigid.xml", nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  robosim::core::Task task;
  task.joints = {"theta"};
  task.joint_reference = std::make_shared<robosim::core::ConstantReference>(Eigen::VectorXd::Constant(1, 0.5));
  robosim::core::ParamSet params(@NAME@::describe().params);
  params.setAssignment("kp=80", "--controller-set");
  std::unique_ptr<robosim::core::Controller> c = @NAME@::describe().make(task, params);

  robosim::core::ModelTerms terms(m, c->request().frames);
  c->configure(terms);
  const double q[2] = {0.1, 0.1}, qd[2] = {0.3, 0.3};
  terms.evaluate(q, qd);
  robosim::core::Observation obs;
  obs.q = Eigen::Vector2d(q[0], q[1]);
  obs.qd = Eigen::Vector2d(qd[0], qd[1]);
  obs.model = &terms;
  robosim::core::ControllerOutput out;
  out.command.value.setZero(m->nv);
  out.signals.setZero(static_cast<Eigen::Index>(c->signals().size()));
  out.state_dot.setZero(static_cast<Eigen::Index>(c->state().size()));
  const Eigen::VectorXd z = Eigen::VectorXd::Constant(1, 0.2);
  c->compute(obs, z, out);

  const double e = 0.5 - 0.1, e_dot = -0.3;
  EXPECT_NEAR(out.command.value[0], 80 * e + 20 * e_dot + 50 * 0.2, 1e-12);
  EXPECT_NEAR(out.state_dot[0], e, 1e-15);
  EXPECT_EQ(out.command.value[1], 0.0) << "the passive dof gets nothing";
  EXPECT_NEAR(out.signals[0], e, 1e-15);
  ASSERT_EQ(c->signals().size(), 2u);
  EXPECT_EQ(c->signals()[1].name, "u_i_theta") << "the PID's integral action, as the exercise's own-law checks name it";
  EXPECT_NEAR(out.signals[1], 50 * 0.2, 1e-12);
  mj_deleteModel(m);
}

}  // namespace
