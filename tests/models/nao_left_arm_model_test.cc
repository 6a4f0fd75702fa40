// NAO left arm (seed 002 ex. 1): the MJCF/URDF built from the technical sheet's joint axes
// against the DH table derived for it: hand-base pose at random q, M and bias against the
// DH Lagrangian with the links' inertial data moved into their DH frames.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "scenarios/reference/nao_left_arm.h"
#include "sim/model_loader.h"
#include "tests/support/compare.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::nao_left_arm_model_test {
namespace {

namespace nao = reference::nao_left_arm;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

using test::relErr;

// Inertial data of the model's bodies (body frames = torso axes at q = 0) moved into the
// DH frames, whose axes at q = 0 are (torso coordinates):
//   frame 1 (x_T, y_T, z_T) at the shoulder S;  frame 2 (y_T, z_T, x_T) at S + (0, 0.015, 0);
//   frame 3 (y_T, -x_T, z_T) at the elbow E;     frame 4 (x_T, y_T, z_T) at the hand base H.
std::vector<reference::DhLink> naoLinks() {
  auto links = nao::dhTable();
  const Vector3d S(0, 0.098, 0.100), E = S + Vector3d(0.105, 0.015, 0), H = E + Vector3d(0.05595, 0, 0);
  Matrix3d R1 = Matrix3d::Identity(), R2, R3, R4 = Matrix3d::Identity();
  R2 << Vector3d::UnitY(), Vector3d::UnitZ(), Vector3d::UnitX();
  R3 << Vector3d::UnitY(), -Vector3d::UnitX(), Vector3d::UnitZ();
  const Vector3d origin_B[4] = {S, S, E, E}, origin_DH[4] = {S, S + Vector3d(0, 0.015, 0), E, H};
  const Matrix3d R[4] = {R1, R2, R3, R4};
  const double mass[4] = {0.09304, 0.15777, 0.06483, 0.07761};
  const Vector3d com_B[4] = {{-0.00165, -0.02663, 0.00014}, {0.02455, 0.00563, 0.0033}, {-0.02744, 0.0, -0.00014},
                             {0.02556, 0.00281, 0.00076}};
  const Vector3d I_B[4] = {{3.1e-5, 1.4e-5, 3.1e-5}, {8.7e-5, 2.6e-4, 2.5e-4}, {5.6e-6, 7.7e-5, 7.8e-5},
                           {2.6e-5, 2.8e-5, 3.9e-5}};
  for (int i = 0; i < 4; ++i) {
    links[i].mass = mass[i];
    links[i].com_i = R[i].transpose() * (origin_B[i] + com_B[i] - origin_DH[i]);
    links[i].inertia_i = R[i].transpose() * I_B[i].asDiagonal() * R[i];
  }
  return links;
}

TEST(NaoLeftArm, StretchedForwardPoseFromTheDhTable) {
  // q = 0 (NAO) is the arm stretched forward: the hand base straight ahead of the shoulder.
  const Eigen::Matrix4d T = nao::handBase(Eigen::Vector4d::Zero());
  EXPECT_LT((T.block<3, 1>(0, 3) - Vector3d(0.105 + 0.05595, 0.098 + 0.015, 0.100)).norm(), 1e-12);
  EXPECT_LT((T.block<3, 3>(0, 0) - Matrix3d::Identity()).norm(), 1e-12);
}

class NaoModel : public ::testing::TestWithParam<const char*> {};

TEST_P(NaoModel, MatchesTheDhTableAndLagrangian) {
  auto m = sim::loadModel(GetParam());
  ASSERT_EQ(m->nv, 4);
  sim::DataPtr d(mj_makeData(m.get()));
  test::PointTerms hand(m.get(), "hand_base");
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "hand_base");
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "hand_base");
  const auto links = naoLinks();
  const Matrix3d R_T0 = nao::torsoToFrame0().block<3, 3>(0, 0);
  const Vector3d gravity_0 = R_T0.transpose() * Vector3d(0, 0, -9.81);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-2, 2), rate(-3, 3);
  for (int k = 0; k < 120; ++k) {
    VectorXd q(4), qd(4);
    for (int i = 0; i < 4; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
    }
    for (int i = 0; i < 4; ++i) d->qpos[i] = q[i];
    mj_kinematics(m.get(), d.get());
    const Eigen::Matrix4d T = nao::handBase(q);
    const double* pos = site >= 0 ? d->site_xpos + 3 * site : d->xpos + 3 * body;
    const double* mat = site >= 0 ? d->site_xmat + 9 * site : d->xmat + 9 * body;
    EXPECT_LT((Eigen::Map<const Vector3d>(pos) - T.block<3, 1>(0, 3)).norm(), 1e-12);
    EXPECT_LT((Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat) - T.block<3, 3>(0, 0)).norm(), 1e-12);
    hand.evaluate(q, qd);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> J =
        reference::dhPointJacobian(links, q, T.block<3, 1>(0, 3), nao::torsoToFrame0());
    EXPECT_LT(relErr(hand.J(), J), 1e-12);
    const auto dyn = reference::dhDynamics(links, q, qd, gravity_0);
    EXPECT_LT(relErr(hand.M(), dyn.M), 1e-9);
    EXPECT_LT(relErr(hand.bias(), dyn.c + dyn.g), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(MjcfAndUrdf, NaoModel, ::testing::Values("models/nao_left_arm.xml", "models/nao_left_arm.urdf"),
                         [](const auto& info) { return info.index == 0 ? std::string("mjcf") : std::string("urdf"); });

TEST(NaoLeftArm, UrdfJointsAndLimitsMatchTheMjcf) {
  const auto urdf = urdf::parseURDFFile(sim::resolveModelPath("models/nao_left_arm.urdf"));
  ASSERT_TRUE(urdf);
  auto m = sim::loadModel("models/nao_left_arm.xml");
  for (const char* j : {"LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll"}) {
    const auto joint = urdf->getJoint(j);
    ASSERT_TRUE(joint && joint->limits) << j;
    EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j);
    ASSERT_GE(id, 0) << j;
    EXPECT_DOUBLE_EQ(joint->limits->lower, m->jnt_range[2 * id]) << j;
    EXPECT_DOUBLE_EQ(joint->limits->upper, m->jnt_range[2 * id + 1]) << j;
  }
}

}  // namespace
}  // namespace robosim::nao_left_arm_model_test
