// spatial4r_kinematics (seed 004 ex. 1-2): the minimum-norm joint velocity for the defaults and
// for other DH lengths, and the singularity the second set meets while holding v_b. Expected
// figures from an independent derivation (docs/derivations/spatial4r_kinematics.py).
#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::spatial4r_kinematics_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("spatial4r_kinematics", args); }

TEST(Spatial4rKinematics, TheDefaults) {
  const std::string dir = test::defaultRun("spatial4r_kinematics");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["qd_b"][1].get<double>(), -1.777777777778, 1e-11);
  EXPECT_NEAR(v["qd_b"][2].get<double>(), -0.2222222222222, 1e-11);
  EXPECT_NEAR(v["q3_singular"][0].get<double>(), 1.768191886645, 1e-11);
  EXPECT_NEAR(v["q3_singular"][1].get<double>(), -1.373400766945, 1e-11);
  EXPECT_NEAR(v["p_stretch"][2].get<double>(), 0.333 + 0.45 + 0.5, 1e-12);
}

TEST(Spatial4rKinematics, OtherLengthsMeetTheElbowSingularity) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--check --quiet --render none --set d1=0.4 --set a2=0.5 --set a3=0.2 --set d4=0.3 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);
  EXPECT_NEAR(s["values"]["qd_b"][1].get<double>(), -0.6666666666667, 1e-11);
  EXPECT_NEAR(s["values"]["qd_b"][2].get<double>(), -2.666666666667, 1e-11);
  EXPECT_NEAR(s["values"]["vb_regular_until"].get<double>(), 0.1468105589, 2e-5);
  ASSERT_EQ(s["notes"].size(), 1u);
  EXPECT_NE(s["notes"][0].get<std::string>().find("singularity"), std::string::npos);
}

TEST(Spatial4rKinematics, OtherVelocitiesAndStarts) {
  for (const char* args : {"--set v_b=0,0.5,-0.3 --set rho=-2", "--set q0=0.3,-0.5,-0.4,0.2 --set t_vb=0.1"}) {
    const std::string dir = freshDir(test::testName() + args);
    const test::Result r = run(std::string("--check --quiet --render none ") + args + " --out " + dir);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace robosim::spatial4r_kinematics_test
