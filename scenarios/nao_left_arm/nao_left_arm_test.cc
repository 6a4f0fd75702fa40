// nao_left_arm (seed 002 ex. 1): the DH table and the stretched pose, the hand base at other
// poses (independent elementary-rotation chain, docs/derivations/nao_left_arm.py), and targets outside
// the datasheet's limits refused.
#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::nao_left_arm_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("nao_left_arm", args); }

TEST(NaoLeftArm, StretchedPoseAndTorsoTransform) {
  const std::string dir = test::defaultRun("nao_left_arm");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto s = readSummary(dir);
  const auto v = s["values"];
  EXPECT_NEAR(v["hand_stretch"][0].get<double>(), 0.16095, 1e-12);
  EXPECT_NEAR(v["hand_stretch"][1].get<double>(), 0.113, 1e-12);
  EXPECT_NEAR(v["T_torso_0"][7].get<double>(), 0.098, 1e-15) << "ShoulderOffsetY in metres";
  EXPECT_EQ(v["dh_table"].size(), 4u);
  EXPECT_EQ(s["notes"].size(), 1u) << "the LElbowRoll limit short of straight is stated";
}

TEST(NaoLeftArm, HandBaseAtOtherPoses) {
  struct Pose {
    const char* q;
    double x, y, z;
  };
  for (const Pose& p : {Pose{"0.5,0.3,-1.0,-0.8", 0.1386372014, 0.1341622082, 0.06274666880},
                        Pose{"-1.0,1.0,0.5,-0.2", 0.04875955154, 0.2353302706, 0.1660753607},
                        Pose{"1.2,-0.2,0.0,-1.5", 0.03575680415, 0.03635707279, 0.008028078209}}) {
    const std::string dir = freshDir(test::testName() + p.q);
    const std::string q = p.q;
    ASSERT_EQ(run("--quiet --render none --set q0=" + q + " --set q_target=" + q + " --out " + dir).code, 0);
    const auto h = readSummary(dir)["values"]["hand_final"];
    EXPECT_NEAR(h[0].get<double>(), p.x, 1e-9) << q;
    EXPECT_NEAR(h[1].get<double>(), p.y, 1e-9) << q;
    EXPECT_NEAR(h[2].get<double>(), p.z, 1e-9) << q;
  }
}

TEST(NaoLeftArm, TargetsOutsideTheLimitsAreRefused) {
  const test::Result r = run("--quiet --render none --set q_target=0,0,0,0 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("LElbowRoll at 0, outside its range"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::nao_left_arm_test
