// The rp_task_frame_fl binary end to end: --check passes for the seed's data and for
// other gains and initial states, the final state matches the golden file, and bad input
// is refused with exit code 2 and nothing written.
//
// Golden file: tests/golden/rp_task_frame_fl.json (final t, q, qd of the default run).
// Regenerate after an intended change with
//   ROBOSIM_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace robosim {
namespace {

namespace fs = std::filesystem;
const std::string kBinary = std::string(ROBOSIM_BINARY_DIR) + "/scenarios/rp_task_frame_fl";

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = kBinary + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string freshDir(std::string name) {
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path d = fs::path(::testing::TempDir()) / ("rp_tffl_" + name);
  fs::remove_all(d);
  return d.string();
}

nlohmann::json summary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  return nlohmann::json::parse(f);
}

TEST(RpTaskFrameFL, SeedDataPassesEveryCheck) {
  const std::string dir = freshDir("seed");
  const Result r = run("--check --quiet --render none --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = summary(dir);
  EXPECT_EQ(s["scenario"], "rp_task_frame_fl");
  EXPECT_EQ(s["steps"], 3000);
  EXPECT_GE(s["checks"].size(), 8u);
  for (const auto& c : s["checks"]) EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
  for (const char* key : {"u0", "p_half", "e_task_half", "A", "Ts"}) EXPECT_TRUE(s["values"].contains(key)) << key;
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_FALSE(fs::exists(dir + "/final.png")) << "--render none draws nothing";
}

// Other gains (under- and over-damped), a moving start, the quintic law and the URDF
// twin: the checks are computed for whatever is set, so they must still pass.
class Variants : public ::testing::TestWithParam<const char*> {};
TEST_P(Variants, ChecksPass) {
  const std::string dir = freshDir(std::string("variant_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const Result r = run(std::string("--check --quiet --render none --out ") + dir + " " + GetParam());
  EXPECT_EQ(r.code, 0) << GetParam() << "\n" << r.output;
  const auto s = summary(dir);
  for (const auto& c : s["checks"]) EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
}
INSTANTIATE_TEST_SUITE_P(
    Settings, Variants,
    ::testing::Values("--set kp_t=25 --set kd_t=10", "--set kp_t=9 --set kd_t=1 --set kp_n=4 --set kd_n=12",
                      "--set q0=0.4,2.5 --set qd0=-0.3,0.6", "--set timing_law=quintic --set T=3",
                      "--set model=models/rp_planar.urdf", "--set m2=3 --set dc2=1 --set I1=5 --set I2=1",
                      "--set integrator=euler", "--set timing=sampled --set control_period=0.002",
                      "--dt 0.0007 --duration 2.5"),
    [](const auto& info) { return "v" + std::to_string(info.index); });

TEST(RpTaskFrameFL, GoldenFinalState) {
  const std::string dir = freshDir("golden");
  ASSERT_EQ(run("--check --quiet --render none --out " + dir).code, 0);
  const auto fin = summary(dir)["final"];
  const std::string golden = std::string(ROBOSIM_GOLDEN_DIR) + "/rp_task_frame_fl.json";
  if (std::getenv("ROBOSIM_UPDATE_GOLDEN")) {
    std::ofstream(golden) << fin.dump(2) << "\n";
    GTEST_SKIP() << "golden file rewritten: " << golden;
  }
  std::ifstream f(golden);
  ASSERT_TRUE(f) << "missing " << golden;
  const auto ref = nlohmann::json::parse(f);
  // Same code and libraries give the same bits; 1e-9 leaves room for another compiler's
  // floating-point contraction, far below any behavioural change.
  const double tol = 1e-9;
  EXPECT_NEAR(fin["t"].get<double>(), ref["t"].get<double>(), 1e-12);
  for (const char* k : {"q", "qd"}) {
    ASSERT_EQ(fin[k].size(), ref[k].size());
    for (size_t i = 0; i < fin[k].size(); ++i) EXPECT_NEAR(fin[k][i].get<double>(), ref[k][i].get<double>(), tol) << k;
  }
}

TEST(RpTaskFrameFL, ListParamsAndHelp) {
  const Result list = run("--list-params");
  EXPECT_EQ(list.code, 0);
  for (const char* key : {"q0", "Pi", "Pf", "kp_t", "kd_n", "m2", "dc2", "I1", "I2", "integrator"}) {
    EXPECT_NE(list.output.find(key), std::string::npos) << key;
  }
  const Result help = run("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--render"), std::string::npos);
  EXPECT_NE(help.output.find("Exit codes"), std::string::npos);
}

struct BadInput {
  const char* name;
  std::string args;
  const char* message;  // must appear in the output
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name << ": " << b.args; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitTwoWithAClearMessageAndNothingWritten) {
  const std::string dir = freshDir(GetParam().name);
  const Result r = run(GetParam().args + " --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << "crashed: " << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "nothing may be written for bad input";
}

std::string brokenXml() {
  const std::string path = ::testing::TempDir() + "/rp_broken.xml";
  std::ofstream(path) << "<mujoco>\n<worldbody>\n<body name=\"link1\">\n</worldbody>\n</mujoco>\n";
  return path;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInputs,
    ::testing::Values(BadInput{"missing_model", "--set model=models/nope.xml", "model file not found: 'models/nope.xml'"},
                      BadInput{"malformed_xml", "--set model=" + brokenXml(), "Line number=3"},
                      BadInput{"unknown_key", "--set kp=3", "unknown parameter 'kp'; valid keys:"},
                      BadInput{"non_numeric", "--set kp_t=fast", "'fast' is not a number"},
                      BadInput{"nan", "--set m2=nan", "must be finite"},
                      BadInput{"wrong_length", "--set q0=1,2,3", "parameter 'q0' needs 2 numbers"},
                      BadInput{"negative_dt", "--dt -0.001", "--dt must be a finite number > 0"},
                      BadInput{"zero_mass", "--set m2=0", "parameter 'm2' must be > 0"},
                      BadInput{"infeasible_speed", "--set V=1", "cruise speed V=1 m/s is too low"},
                      BadInput{"bad_render", "--render gif", "--render"},
                      BadInput{"odd_width", "--width 641", "even"},
                      BadInput{"unknown_flag", "--frobnicate", "frobnicate"},
                      BadInput{"period_not_multiple", "--set timing=sampled --set control_period=0.0025",
                               "must be a whole multiple of dt"},
                      BadInput{"missing_config", "--config /nonexistent/cfg.yaml", "cannot read config file"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RpTaskFrameFL, UnwritableOutIsExitTwo) {
  const fs::path base = freshDir("unwritable");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const Result r = run("--quiet --render none --out " + (base / "file" / "sub").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
}

TEST(RpTaskFrameFL, SingularityIsExitThreeWithLogsKept) {
  // Starting on axis 1 (q2 = 0) the task Jacobian is singular at once.
  const std::string dir = freshDir("singular");
  const Result r = run("--quiet --render png --width 320 --height 240 --set q0=0,0 --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("singular"), std::string::npos) << r.output;
  const auto s = summary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_TRUE(fs::exists(dir + "/final.png"));
}

TEST(RpTaskFrameFL, DivergenceIsExitThreeWithLogAndVideoFinalized) {
  // Absurd gains with explicit Euler: the closed loop blows up within a few steps.
  const std::string dir = freshDir("diverge");
  const Result r = run("--quiet --render all --width 320 --height 240 --set kp_t=1e9 --set kd_t=1e5 "
                       "--set integrator=euler --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
  const auto s = summary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_GE(s["steps"].get<int>(), 1);
  for (const char* f : {"log.csv", "final.png", "rollout.mp4"}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
}

TEST(RpTaskFrameFL, YamlConfigWithSetOverriding) {
  const std::string dir = freshDir("yaml");
  const std::string cfg = ::testing::TempDir() + "/rp_fig5.yaml";
  std::ofstream(cfg) << "# seed 000, Fig. 5\nkp_t: 25\nkd_t: 10\nq0: [0.1, 2.2]\n";
  const Result r = run("--check --quiet --render none --config " + cfg + " --set kd_t=11 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto p = summary(dir)["params"];
  EXPECT_EQ(p["kp_t"], 25);
  EXPECT_EQ(p["kd_t"], 11) << "--set wins over --config";
  EXPECT_EQ(p["q0"][1], 2.2);
}

TEST(RpTaskFrameFL, RendersPngPlotsAndMp4) {
  const std::string dir = freshDir("render");
  const Result r = run("--quiet --render all --duration 0.5 --width 320 --height 240 --fps 20 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"final.png", "rollout.mp4", "plots/task_error.png", "plots/cartesian_error.png",
                        "plots/position.png", "plots/command.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
    EXPECT_GT(fs::file_size(dir + "/" + f), 1000u) << f;
  }
}

}  // namespace
}  // namespace robosim
