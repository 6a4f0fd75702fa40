// rp_task_frame_fl (seed 000 ex. 2) beyond the defaults: the checks are computed for whatever is
// set, so they pass for other gains, starts, laws and models; a short run lists what it skipped;
// a singular start and a divergence are simulation failures that keep what was computed.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::rp_task_frame_fl_test {
namespace {

namespace fs = std::filesystem;
using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("rp_task_frame_fl", args); }

// A copy of models/rp_planar.xml with one piece of text replaced, under the test temp dir.
std::string modifiedModel(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(std::string(ROBOSIM_SOURCE_DIR) + "/models/rp_planar.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << xml;
  return path;
}

class RpTaskFrameFLVariants : public ::testing::TestWithParam<const char*> {};
TEST_P(RpTaskFrameFLVariants, ChecksPass) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run(std::string("--check --quiet --render none --out ") + dir + " " + GetParam());
  EXPECT_EQ(r.code, 0) << GetParam() << "\n" << r.output;
  const auto s = readSummary(dir);
  for (const auto& c : s["checks"]) EXPECT_TRUE(c["pass"].is_null() || c["pass"].get<bool>()) << c.dump();
}
INSTANTIATE_TEST_SUITE_P(
    Settings, RpTaskFrameFLVariants,
    ::testing::Values("--set kp_t=25 --set kd_t=10", "--set kp_t=9 --set kd_t=1 --set kp_n=4 --set kd_n=12",
                      "--set q0=0.4,2.5 --set qd0=-0.3,0.6", "--set timing_law=quintic --set T=3",
                      "--set model=models/rp_planar.urdf", "--set m2=3 --set dc2=1 --set I1=5 --set I2=1",
                      "--set controller_model=models/rp_planar.urdf --set m2=12",
                      "--set integrator=euler", "--set timing=sampled --set control_period=0.002",
                      "--dt 0.0007 --duration 2.45"),
    test::NamedByArgs());

TEST(RpTaskFrameFL, SeedValuesAndAnIndependentU0) {
  const std::string dir = test::defaultRun("rp_task_frame_fl");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto s = readSummary(dir);
  for (const char* key : {"u0", "p_half", "e_task_half", "A", "Ts", "e_task_max_dev"}) EXPECT_TRUE(s["values"].contains(key)) << key;
  const auto u0 = test::findCheck(s, "u0");
  ASSERT_FALSE(u0.is_null()) << "no check u0";
  EXPECT_NE(u0["source"].get<std::string>().find("closed-form solution"), std::string::npos);
  EXPECT_TRUE(test::findCheck(s, "pd_T").is_null()) << "a check that could not fail";
  EXPECT_EQ(s["steps"], 3000);
}

TEST(RpTaskFrameFL, AShortRunIsIncompleteListsTheChecksItSkippedAndFailsCheck) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--check --quiet --render none --duration 0.5 --out " + dir);
  EXPECT_EQ(r.code, 1) << "a check the defaults evaluate was skipped\n" << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["counts"]["skipped"], 1);
  EXPECT_EQ(s["status"], "incomplete") << "an unverified run is not ok";
  const auto p_half = test::findCheck(s, "p_half");
  ASSERT_FALSE(p_half.is_null()) << "no check p_half";
  EXPECT_TRUE(p_half["skipped"].get<bool>());
  EXPECT_TRUE(p_half["required"].get<bool>());
  EXPECT_NE(p_half["reason"].get<std::string>().find("before T/2"), std::string::npos);
  // A variant without the check (a quintic law has no ramp) is not held against --check.
  EXPECT_EQ(run("--check --quiet --render none --set timing_law=quintic --out " + dir).code, 0);
}

TEST(RpTaskFrameFL, ParametersReachTheControllerModelAndAWrongOneFailsHonestly) {
  // The URDF twin as controller model with m2 = 12: the binding reaches both models, so the
  // loop stays exactly linearized.
  const std::string dir = freshDir(test::testName());
  EXPECT_EQ(run("--check --quiet --render none --set controller_model=models/rp_planar.urdf --set m2=12 --out " + dir).code, 0);
  // A controller model whose end effector sits 5 cm off (a geometry no parameter binds): the
  // closed form no longer holds, and the summary says so.
  const std::string wrong = modifiedModel("rp_offset_ee.xml", "<site name=\"ee\" pos=\"0 0 0\"", "<site name=\"ee\" pos=\"0.05 0 0\"");
  const test::Result r = run("--check --quiet --render none --set controller_model=" + wrong + " --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "checks_failed");
  EXPECT_GT(s["counts"]["failed"].get<int>(), 0);
}

TEST(RpTaskFrameFL, AJointLimitIsNotedAndTheChecksFailHonestly) {
  // A path through the origin drives the prismatic joint onto its lower limit (0.1 m).
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--check --quiet --render none --set Pi=1,1 --set Pf=-1,-1 --set q0=0.785398,1.414214 "
                             "--set timing_law=quintic --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "checks_failed");
  ASSERT_EQ(s["notes"].size(), 1u);
  EXPECT_NE(s["notes"][0].get<std::string>().find("joint 'q2' reaches the end of its range"), std::string::npos);
}

TEST(RpTaskFrameFL, SingularityIsExitThreeWithLogsKept) {
  // Starting on axis 1 (q2 = 0) the task Jacobian is singular at once; the model's range keeps
  // q2 >= 0.1 m, so the test takes a copy without it.
  const std::string dir = freshDir(test::testName());
  const std::string unlimited = modifiedModel("rp_unlimited.xml", "range=\"0.1 8\"", "");
  const test::Result r = run("--quiet --render png --width 320 --height 240 --set q0=0,0 --set model=" + unlimited +
                             " --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("singular"), std::string::npos) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_TRUE(fs::exists(dir + "/final.png"));
}

TEST(RpTaskFrameFL, DivergenceIsExitThreeWithLogAndVideoFinalized) {
  // Absurd gains with explicit Euler: the closed loop blows up within a few steps.
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--quiet --render all --width 320 --height 240 --set kp_t=1e9 --set kd_t=1e5 "
                             "--set integrator=euler --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_GE(s["steps"].get<int>(), 1);
  EXPECT_GT(s["final"]["t"].get<double>(), 0.0) << "the last row is the last finite state, not a reset";
  for (const char* f : {"log.csv", "final.png", "rollout.mp4"}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
}

TEST(RpTaskFrameFL, YamlConfigWithSetOverriding) {
  const std::string dir = freshDir(test::testName());
  const std::string cfg = ::testing::TempDir() + "/rp_fig5.yaml";
  std::ofstream(cfg) << "# seed 000, Fig. 5\nkp_t: 25\nkd_t: 10\nq0: [0.1, 2.2]\n";
  const test::Result r = run("--check --quiet --render none --config " + cfg + " --set kd_t=11 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto p = readSummary(dir)["params"];
  EXPECT_EQ(p["kp_t"], 25);
  EXPECT_EQ(p["kd_t"], 11) << "--set wins over --config";
  EXPECT_EQ(p["q0"][1], 2.2);
}

struct BadInput {
  const char* name;
  std::string args;
  const char* message;
};
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name << ": " << b.args; }
class RpTaskFrameFLBadInputs : public ::testing::TestWithParam<BadInput> {};
TEST_P(RpTaskFrameFLBadInputs, ExitTwoWithAClearMessageAndNothingWritten) {
  const std::string dir = freshDir(std::string("rp_bad_") + GetParam().name);
  const test::Result r = run(GetParam().args + " --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}
INSTANTIATE_TEST_SUITE_P(Cases, RpTaskFrameFLBadInputs,
                         ::testing::Values(BadInput{"zero_mass", "--set m2=0", "parameter 'm2' must be > 0"},
                                           BadInput{"infeasible_speed", "--set V=1", "cruise speed V=1 m/s is too low"},
                                           BadInput{"same_points", "--set Pf=2,3", "zero length"},
                                           BadInput{"prismatic_first", "--set model=models/polar2r.xml",
                                                    "joint 'q2' is not a slide"},
                                           BadInput{"outside_range", "--set q0=0,-2",
                                                    "q0 puts joint 'q2' at -2, outside its range [0.1, 8]"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace robosim::rp_task_frame_fl_test
