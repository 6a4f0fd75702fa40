// Every URDF twin against its MJCF: urdfdom parses it; joint names, types and limits agree;
// M, bias and the task frame's pose agree to 1e-9 at random states.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "sim/model_loader.h"
#include "tests/support/point_terms.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::urdf_twins_test {
namespace {

struct Twin {
  const char* name;
  const char* point;  // site in the MJCF, body of the same name in the URDF
};

void PrintTo(const Twin& t, std::ostream* os) { *os << t.name << " (" << t.point << ")"; }

class UrdfTwin : public ::testing::TestWithParam<Twin> {};

TEST_P(UrdfTwin, JointsAndDynamicsAgree) {
  const std::string base = std::string("models/") + GetParam().name;
  auto mj = sim::loadModel(base + ".xml");
  auto ur = sim::loadModel(base + ".urdf");
  ASSERT_EQ(mj->nv, ur->nv);
  const auto parsed = urdf::parseURDFFile(sim::resolveModelPath(base + ".urdf"));
  ASSERT_TRUE(parsed) << "urdfdom cannot parse " << base << ".urdf";
  int moving = 0;
  for (const auto& [name, joint] : parsed->joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;
    ++moving;
    const int id = mj_name2id(mj.get(), mjOBJ_JOINT, name.c_str());
    ASSERT_GE(id, 0) << "MJCF lacks joint " << name;
    const bool rotary = joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS;
    EXPECT_EQ(mj->jnt_type[id], rotary ? mjJNT_HINGE : mjJNT_SLIDE) << name;
    const bool limited = joint->type != urdf::Joint::CONTINUOUS;
    EXPECT_EQ(static_cast<bool>(mj->jnt_limited[id]), limited) << name;
    if (limited) {
      EXPECT_DOUBLE_EQ(joint->limits->lower, mj->jnt_range[2 * id]) << name;
      EXPECT_DOUBLE_EQ(joint->limits->upper, mj->jnt_range[2 * id + 1]) << name;
    }
  }
  EXPECT_EQ(moving, mj->njnt);

  test::PointTerms a(mj.get(), GetParam().point), b(ur.get(), GetParam().point);
  sim::DataPtr da(mj_makeData(mj.get())), db(mj_makeData(ur.get()));
  const int site = mj_name2id(mj.get(), mjOBJ_SITE, GetParam().point);
  const int body = mj_name2id(ur.get(), mjOBJ_BODY, GetParam().point);
  ASSERT_GE(site, 0);
  ASSERT_GE(body, 0);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd q(mj->nq), qd(mj->nv);
    for (int i = 0; i < mj->nq; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    a.evaluate(q, qd);
    b.evaluate(q, qd);
    EXPECT_LT((a.M() - b.M()).norm(), 1e-9 * std::max(1.0, a.M().norm()));
    EXPECT_LT((a.bias() - b.bias()).norm(), 1e-9 * std::max(1.0, a.bias().norm()));
    for (int i = 0; i < mj->nq; ++i) da->qpos[i] = db->qpos[i] = q[i];
    mj_kinematics(mj.get(), da.get());
    mj_kinematics(ur.get(), db.get());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(da->site_xpos[3 * site + i], db->xpos[3 * body + i], 1e-9);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(da->site_xmat[9 * site + i], db->xmat[9 * body + i], 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, UrdfTwin,
                         ::testing::Values(Twin{"rp_planar", "ee"}, Twin{"planar2r", "ee"}, Twin{"planar2r_vertical", "ee"},
                                           Twin{"planar3r", "ee"}, Twin{"planar3r_vertical", "ee"}, Twin{"polar2r", "tip"},
                                           Twin{"polar2r_payload", "tip"}, Twin{"spatial4r", "tcp"},
                                           Twin{"nao_left_arm", "hand_base"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace robosim::urdf_twins_test
