// Controllers from outside the tree, run by the installed robosim (docs/user/own-controller.md):
// the plug-ins of tests/plugins/ — a correct re-implementation of four exercises' laws, each graded
// as that law and passing every check, and a wrong one of each that a teacher would recognise,
// failing the checks one would expect with messages that say what went wrong — and what the runner
// does for any controller (integrators, timing, trials, signals with units, renders, the report).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "tests/outside/outside.h"
#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

namespace robosim::outside_test {
namespace {

namespace fs = std::filesystem;

struct Grading {
  const char* scenario;
  const char* plugin;
  int exit_code;
  std::set<std::string> failed;  // the checks that fail; every other check passes (none skipped)
  const char* why;               // what a failed check's source must say
};

std::ostream& operator<<(std::ostream& os, const Grading& g) { return os << g.plugin; }

class PluginGrading : public ::testing::TestWithParam<Grading> {};

TEST_P(PluginGrading, TheExerciseGradesItByWhatThePlantDid) {
  const Grading& g = GetParam();
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled(std::string(g.scenario) + " --controller " + plugin(g.plugin) + " --check --quiet --render none --out " + dir);
  ASSERT_EQ(r.code, g.exit_code) << r.output;
  const auto s = test::readSummary(dir);
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["status"], g.exit_code == 0 ? "ok" : g.exit_code == 1 ? "checks_failed" : "simulation_failed");
  EXPECT_EQ(s["controller_source"], "--controller");
  const auto& p = s["plugin"];
  EXPECT_EQ(p["file"], fs::canonical(plugin(g.plugin)).string());
  EXPECT_EQ(p["version"], "1.0");
  EXPECT_EQ(p["sha256"], sha256(plugin(g.plugin)));
  EXPECT_EQ(p["graded_as"].get<std::string>().rfind("the exercise's own law", 0), 0u) << p.dump();
  EXPECT_EQ(p["compute_allocations"], 0) << "each of these plug-ins computes without allocating";
  EXPECT_GT(p["compute_calls"].get<long>(), 100);
  // The exercise's prescribed gains reached the plug-in (its parameters as it was built).
  EXPECT_EQ(p["params"], s["controller_params"]);
  std::set<std::string> failed, passed;
  std::string failed_sources;
  for (const auto& c : s["checks"]) {
    ASSERT_FALSE(c.value("skipped", false)) << "graded as the exercise's law, every check applies: " << c.dump();
    (c["pass"].get<bool>() ? passed : failed).insert(c["name"].get<std::string>());
    if (!c["pass"].get<bool>()) failed_sources += c["source"].get<std::string>() + "\n";
  }
  EXPECT_EQ(failed, g.failed);
  // The failed checks say what the plant should have done, and so what went wrong.
  if (!g.failed.empty()) EXPECT_NE(failed_sources.find(g.why), std::string::npos) << failed_sources;
  EXPECT_GE(passed.size() + failed.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(
    Laws, PluginGrading,
    ::testing::Values(
        Grading{"rp_task_frame_fl", "my_fl", 0, {}, ""},
        // R^T where R belongs: the tangent and normal errors couple, so neither follows eq. (6).
        Grading{"rp_task_frame_fl", "my_fl_sign_flipped", 1, {"u0", "p_half", "e_task_max_dev"}, "eq. (6)"},
        Grading{"mass_pulley_pid", "my_pid", 0, {}, ""},
        // KD/2: still stable, but not the closed loop of the prescribed gains.
        Grading{"mass_pulley_pid", "my_pid_half_kd", 1,
                {"envelope_rate", "poles", "theta_max_dev", "theta_to_theta_d", "integral_force_to_gravity"},
                "KD"},
        Grading{"polar2r_adaptive", "my_slotine_li", 0, {}, ""},
        // Y's rows paired with the wrong joints: V rises and the run diverges (exit 3), graded on its rows.
        Grading{"polar2r_adaptive", "my_slotine_li_transposed", 3, {"tracking_converges", "lyapunov_max_increase"},
                "the run diverged"},
        Grading{"planar2r_circle", "my_circle", 0, {}, ""},
        // 004's printed eq. (20): R and R^T swapped, the rotation term's sign flipped.
        Grading{"planar2r_circle", "my_circle_printed_20", 1, {"qd0", "task_err_ratio", "task_error_history"},
                "R K R^T - Omega"}),
    test::NamedByPrinted());

// The failing checks are named in report.html too, and the plug-in with them.
TEST(PluginReport, TheReportNamesThePlugInAndItsFailedChecks) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("rp_task_frame_fl --controller " + plugin("my_fl_sign_flipped") +
                              " --check --quiet --render png --width 160 --height 120 --out " + dir);
  ASSERT_EQ(r.code, 1) << r.output;
  std::ifstream in(dir + "/report.html");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(page.empty());
  for (const char* name : {"p_half", "e_task_max_dev", "u0", "my_fl"}) EXPECT_NE(page.find(name), std::string::npos) << name;
  const std::string sha = sha256(plugin("my_fl_sign_flipped"));
  EXPECT_NE(page.find("libmy_fl_sign_flipped.so (my_fl 1.0; sha256 " + sha.substr(0, 12)), std::string::npos) << page;
  EXPECT_NE(page.find("the exercise&apos;s own law (task_frame_fl)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/final.png"));
}

// What the runner does for a built-in controller it does for a plug-in: its state integrated by RK4
// or Euler with the plant's, continuous or sampled timing, every trial, its signals and state logged
// with their units, the renders.
struct RunnerCase {
  const char* label;
  const char* args;
};
std::ostream& operator<<(std::ostream& os, const RunnerCase& c) { return os << c.label; }
class PluginRunner : public ::testing::TestWithParam<RunnerCase> {};

TEST_P(PluginRunner, RunsTheExerciseAsForItsOwnLaw) {
  const std::string dir = test::freshDir(test::testName()), own = dir + "_own";
  const std::string common = std::string(" --quiet --render none ") + GetParam().args;
  const auto r = runInstalled("mass_pulley_pid --controller " + plugin("my_pid") + common + " --out " + dir);
  const auto o = runInstalled("mass_pulley_pid" + common + " --out " + own);
  ASSERT_EQ(r.code, o.code) << r.output << o.output;
  const auto s = test::readSummary(dir), so = test::readSummary(own);
  EXPECT_EQ(s["params"], so["params"]);
  EXPECT_EQ(s["steps"], so["steps"]);
  // The same law with the same gains: the plant ends where it ends under robosim's own PID.
  const auto q = s["final"]["q"], qo = so["final"]["q"];
  ASSERT_EQ(q.size(), qo.size());
  for (size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(q[i].get<double>(), qo[i].get<double>(), 1e-9) << i;
  // Its state and signals in the log, with units.
  EXPECT_EQ(s["units"]["z_theta"], "m s");
  EXPECT_EQ(s["units"]["u_i_theta"], "N");
  EXPECT_FALSE(test::readCsvColumns(dir + "/log.csv", {"z_theta"})[0].empty());
  EXPECT_EQ(s["counts"], so["counts"]);
}

INSTANTIATE_TEST_SUITE_P(Settings, PluginRunner,
                         ::testing::Values(RunnerCase{"rk4", "--duration 2"},
                                           RunnerCase{"euler", "--duration 2 --set integrator=euler"},
                                           RunnerCase{"sampled", "--duration 2 --set timing=sampled --set control_period=0.005"}),
                         test::NamedByPrinted());

TEST(PluginRunner, RunsEveryTrialAndRendersTheVideo) {
  // The ILC exercise's three trials, with a plug-in (graded as another law: its own law learns).
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("mass_pulley_ilc --controller " + plugin("my_pid") +
                              " --quiet --render all --width 160 --height 120 --fps 10 --out " + dir);
  ASSERT_LE(r.code, 1) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["plugin"]["graded_as"], "another law");
  EXPECT_GE(s["trials"].get<int>(), 2);
  const auto trials = test::readCsvColumns(dir + "/log.csv", {"trial"})[0];
  ASSERT_FALSE(trials.empty());
  EXPECT_EQ(trials.back() - trials.front() + 1, s["trials"].get<double>()) << "every trial ran";
  const auto probe = test::runCommand("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                                      "-of csv=p=0 '" + dir + "/rollout.mp4'");
  ASSERT_EQ(probe.code, 0) << probe.output;
  EXPECT_GT(std::stoi(probe.output), 10);
  EXPECT_TRUE(fs::exists(dir + "/report.html"));
}

TEST(PluginParams, ListParamsShowsThePlugInsParametersWithTheExercisesValues) {
  const auto r = runInstalled("rp_task_frame_fl --controller " + plugin("my_fl") + " --list-params");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Controller 'my_fl' (a plug-in graded as the exercise's own law"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("proportional gain along each task-frame axis"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4,16"), std::string::npos) << "the exercise's kp: " << r.output;
  EXPECT_NE(r.output.find("Plug-in: " + fs::canonical(plugin("my_fl")).string()), std::string::npos) << r.output;
}

TEST(PluginParams, ControllerConfigAndControllerSetReachThePlugIn) {
  // A plug-in graded as another law (the template's PD on the mass-pulley) takes the user's values:
  // the file's, then --controller-set's.
  const std::string dir = test::freshDir(test::testName());
  fs::create_directories(dir + "_cfg");
  std::ofstream(dir + "_cfg/gains.yaml") << "kp: 150\nkd: 30\n";
  const auto r = runInstalled("mass_pulley_pid --controller " + templatePlugin() + " --controller-config " + dir +
                              "_cfg/gains.yaml --controller-set kd=35 --quiet --render none --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["plugin"]["params"]["kp"], nlohmann::json::array({150.0}));
  EXPECT_EQ(s["plugin"]["params"]["kd"], nlohmann::json::array({35.0}));
  EXPECT_EQ(s["plugin"]["graded_as"], "another law");
}

}  // namespace
}  // namespace robosim::outside_test
