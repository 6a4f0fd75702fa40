// Another controller on an exercise (--controller, --controller-set, a config file's controller
// section): computed_torque on rp_task_frame_fl (task space) and mass_pulley_pid (joint space),
// graded by what the plant did — what it achieves passes, what it cannot fails, what only the
// exercise's law means is not applicable with its reason — and the bad choices, each exit 2.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::controller_choice_test {
namespace {

namespace fs = std::filesystem;
using test::freshDir;
using test::readSummary;

// The checks of a summary by name: "pass", "FAIL" or "n/a" (skipped, with its reason).
std::map<std::string, std::string> verdicts(const nlohmann::json& s) {
  std::map<std::string, std::string> v;
  for (const auto& c : s["checks"]) {
    v[c["name"]] = c.value("skipped", false) ? "n/a" : c["pass"].get<bool>() ? "pass" : "FAIL";
  }
  return v;
}

// Every named check is in the summary with the verdict ("pass", "FAIL" or "n/a").
void expectVerdicts(const std::map<std::string, std::string>& v, std::initializer_list<const char*> names,
                    const std::string& verdict) {
  for (const char* name : names) {
    ASSERT_EQ(v.count(name), 1u) << name;
    EXPECT_EQ(v.at(name), verdict) << name;
  }
}

TEST(ControllerChoice, ComputedTorqueOnTheRpPathFailsWhatItsWorldGainsCannotRealize) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("rp_task_frame_fl", "--quiet --render none --check --controller computed_torque --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["controller"], "computed_torque");
  EXPECT_EQ(s["controller_source"], "--controller");
  EXPECT_EQ(s["controller_params"]["kp"], nlohmann::json::array({25.0}));
  EXPECT_EQ(s["status"], "checks_failed");
  const auto v = verdicts(s);
  // Isotropic world-axis gains (25, 10) cannot give the exercise's (4, 4) tangent and (16, 8)
  // normal dynamics: the closed-form checks and the force they imply at t = 0 fail.
  EXPECT_EQ(v.at("p_half"), "FAIL");
  EXPECT_EQ(v.at("e_task_max_dev"), "FAIL");
  EXPECT_EQ(v.at("u0"), "FAIL");
  EXPECT_EQ(v.at("M_q0"), "pass");
  EXPECT_EQ(v.at("Ts"), "pass");
  // The log holds the controller's own signals, and the exercise's columns computed from the plant.
  const auto cols = test::readCsvColumns(dir + "/log.csv", {"e_x", "err_t", "ref_x"});
  for (const auto& c : cols) EXPECT_FALSE(c.empty());
}

TEST(ControllerChoice, ComputedTorquePassesWhereItRealizesTheExercisesDynamics) {
  // Equal tangent and normal gains: then world-axis gains are task-frame gains, and every check
  // of eq. (6) holds for computed torque too.
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("rp_task_frame_fl", "--quiet --render none --check --set kp_n=4 --set kd_n=4 "
                                                     "--controller computed_torque --controller-set kp=4 --controller-set kd=4 --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["counts"]["passed"], 5);
  EXPECT_EQ(s["counts"]["failed"], 0);
}

TEST(ControllerChoice, ComputedTorqueOnTheMassPulleyIsGradedByThePlant) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("mass_pulley_pid", "--quiet --render png --check --controller computed_torque --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);
  const auto v = verdicts(s);
  EXPECT_EQ(v.at("theta_reaches_theta_d"), "pass");
  EXPECT_EQ(v.at("force_balances_gravity"), "pass");
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(
      v, {"stable", "poles", "theta_max_dev", "F_final", "theta_to_theta_d", "integral_force_to_gravity"}, "n/a"));
  for (const auto& c : s["checks"]) {
    if (c.value("skipped", false)) {
      EXPECT_NE(c["reason"].get<std::string>().find("computed_torque"), std::string::npos) << c.dump();
      EXPECT_FALSE(c["required"].get<bool>()) << "not applicable is not held against --check";
    }
  }
  EXPECT_TRUE(s["values"]["F_integral_final"].is_null()) << "the PID's integral action does not exist here";
  EXPECT_TRUE(fs::exists(dir + "/plots/force.png"));
  // The plant's error decays with computed torque's own poles: e(t) = e0 (1 + 5 t) e^-5t for kp = 25, kd = 10.
  const auto cols = test::readCsvColumns(dir + "/log.csv", {"t", "theta_error"});
  ASSERT_FALSE(cols[0].empty());
  for (size_t k = 0; k < cols[0].size(); k += 500) {
    const double t = cols[0][k], e = 0.5 * (1 + 5 * t) * std::exp(-5 * t);
    EXPECT_NEAR(cols[1][k], e, 2e-4) << "t = " << t;  // the rigid cable is stiff but soft (1e-4 of the gap)
  }
}

// The polar 2R with its unknown 2 kg payload: computed torque on the controller model (no payload)
// cannot track the reference, even with stiff gains (the error shrinks with the gains but stays
// above 1 % of the first tenth's), which is what the adaptive law is for; its Lyapunov and estimate
// checks are not applicable; the error is computed from the plant and the task's reference.
TEST(ControllerChoice, ComputedTorqueWithoutThePayloadDoesNotTrackThePolar2r) {
  for (const char* gains : {"", " --controller-set kp=2500 --controller-set kd=100"}) {
    SCOPED_TRACE(gains);
    const std::string dir = freshDir(test::testName() + gains);
    const auto r = test::runBinary("polar2r_adaptive", std::string("--quiet --render png --width 160 --height 120 --check "
                                                                   "--controller computed_torque") + gains + " --out " + dir);
    EXPECT_EQ(r.code, 1) << r.output;
    const auto s = readSummary(dir);
    const auto v = verdicts(s);
    ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"tracking_converges"}, "FAIL"));
    for (const char* name : {"lyapunov_max_increase", "lyapunov_identity", "rho_converges"}) {
      ASSERT_EQ(v.count(name), 1u) << name;
      EXPECT_EQ(v.at(name), "n/a") << name;
      EXPECT_NE(test::findCheck(s, name)["reason"].get<std::string>().find("computed_torque"), std::string::npos);
    }
    EXPECT_TRUE(s["values"]["rho_hat_final"].is_null()) << "no estimates without the adaptive law";
    EXPECT_GT(s["values"]["tracking_error_reduction"].get<double>(), 0.01);
    EXPECT_TRUE(fs::exists(dir + "/plots/tracking_error.png"));
    EXPECT_FALSE(fs::exists(dir + "/plots/estimates.png")) << "the estimates belong to the adaptive law";
    // The logged error is the plant's, q_d(t) - q with the task's reference: for the rich excitation
    // q_d1(0) = 1.5 sin(0) + 0.6 sin(0.5) rad (the scenario's rich excitation on joint 1: 1.5 sin(t) +
    // 0.6 sin(2.7 t + 0.5), its --help and plan()).
    const auto cols = test::readCsvColumns(dir + "/log.csv", {"t", "q1", "q2", "err_q1", "err_q2"});
    ASSERT_FALSE(cols[0].empty());
    EXPECT_NEAR(cols[3][0], 0.0 + 0.6 * std::sin(0.5) - cols[1][0], 1e-12);
  }
  // The adaptive law's own run has the same plant error as its own signal e = q_d - q.
  const auto own = test::readCsvColumns(test::defaultRun("polar2r_adaptive") + "/log.csv", {"err_q1", "e_q1", "err_q2", "e_q2"});
  ASSERT_FALSE(own[0].empty());
  for (size_t k = 0; k < own[0].size(); k += 997) {
    EXPECT_NEAR(own[0][k], own[1][k], 1e-12);
    EXPECT_NEAR(own[2][k], own[3][k], 1e-12);
  }
}

// A joint-velocity law without feedback on the circle: the exact feed-forward J^-1 p_d' keeps the
// matched starts on the path (those checks pass, read from the plant), but nothing pulls the offset
// start back (its decay checks fail), graded by the plant's end effector and the task's path.
TEST(ControllerChoice, FeedforwardOnlyOnTheCircleKeepsTheMatchedStartsAndFailsTheOffsetOne) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("planar2r_circle", "--quiet --render png --width 160 --height 120 --check "
                                                    "--controller min_norm_velocity --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["controller"], "min_norm_velocity");
  const auto v = verdicts(s);
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"q0_match", "qd0_up", "qd0_down", "max_err_matched"}, "pass"));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"qd0", "task_err_ratio", "task_error_history"}, "FAIL"));
  EXPECT_TRUE(fs::exists(dir + "/plots/task_error.png"));
  // The exercise's own law: its signal e_R equals the plant's error the checks read.
  const auto own = test::readCsvColumns(test::defaultRun("planar2r_circle") + "/log.csv", {"err_rx", "e_rx", "err_ry", "e_ry"});
  ASSERT_FALSE(own[0].empty());
  for (size_t k = 0; k < own[0].size(); k += 997) {
    EXPECT_NEAR(own[0][k], own[1][k], 1e-12);
    EXPECT_NEAR(own[2][k], own[3][k], 1e-12);
  }
}

// The same on the 3R's straight path: the feedforward J# p_d' keeps the matched start on the path, but
// from the offset starts no error decays, so the exercise's requirement (1/10 of the error at T/2)
// and the designed decay fail; q'(0) is not the exercise's law's.
TEST(ControllerChoice, FeedforwardOnlyOnThePathKeepsTheMatchedStartAndFailsTheRequirement) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("planar3r_task_frame", "--quiet --render png --width 160 --height 120 --check "
                                                        "--controller min_norm_velocity --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["controller"], "min_norm_velocity");
  const auto v = verdicts(s);
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"max_err_matched"}, "pass"));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"qd0", "err_ratio_half", "err_ratio_half_bound", "task_error_history"}, "FAIL"));
  EXPECT_TRUE(fs::exists(dir + "/plots/task_error.png"));
  // The exercise's own law: its signals e_t, e_n equal the plant's errors the checks and plots read.
  const auto own = test::readCsvColumns(test::defaultRun("planar3r_task_frame") + "/log.csv", {"err_t", "e_t", "err_n", "e_n"});
  ASSERT_FALSE(own[0].empty());
  for (size_t k = 0; k < own[0].size(); k += 997) {
    EXPECT_NEAR(own[0][k], own[1][k], 1e-9);
    EXPECT_NEAR(own[2][k], own[3][k], 1e-9);
  }
}

// A law that only holds the tip (q' = J# p_d' = 0) keeps it at the origin and the joints in range,
// but does not minimize the joint-range function: every check of the null-space motion fails.
TEST(ControllerChoice, HoldingTheTipWithoutNullSpaceMotionFailsTheOptimization) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("planar3r_joint_range", "--quiet --render none --check --controller min_norm_velocity --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto v = verdicts(readSummary(dir));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"max_ee_drift", "min_limit_margin"}, "pass"));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"q_final", "q1_history", "H_final", "gradH_final", "proj_gradH_final"}, "FAIL"));
  // The exercise's own law: its signals H and |P grad H| equal what the checks compute from the plant's q.
  const auto own = test::readCsvColumns(test::defaultRun("planar3r_joint_range") + "/log.csv",
                                        {"H_q", "H", "proj_gradH_q", "proj_grad_norm"});
  ASSERT_FALSE(own[0].empty());
  for (size_t k = 0; k < own[0].size(); k += 997) {
    EXPECT_NEAR(own[0][k], own[1][k], 1e-12);
    EXPECT_NEAR(own[2][k], own[3][k], 1e-12);
  }
}

// A position-tracking law on the spatial 4R's line (the task's reference starts where q0 puts O4):
// it realizes the line as the exercise's min-norm law does, but has no null-space motion, so only the
// null-space checks fail.
TEST(ControllerChoice, ATrackingLawRealizesTheLineButNotTheNullSpaceMotion) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("spatial4r_kinematics", "--quiet --render none --check --controller kinematic_task_frame --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  const auto v = verdicts(readSummary(dir));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"qd_b", "v_achieved", "vb_line_deviation", "nullspace_ee_drift"}, "pass"));
  ASSERT_NO_FATAL_FAILURE(expectVerdicts(v, {"nullspace_q4_travel"}, "FAIL"));
}

// On the learning exercise another law learns nothing: the ILC's sequence checks do not apply, and it
// is graded on where the last trial ends. A PID with its default gains has not settled by the end of a
// 5 s trial; computed torque (gravity compensated in its model) has.
TEST(ControllerChoice, AnotherLawOnTheLearningExerciseIsGradedWhereItsLastTrialEnds) {
  for (const auto& [law, verdict] : {std::pair<std::string, std::string>{"pid", "FAIL"}, {"computed_torque", "pass"}}) {
    const std::string dir = freshDir(test::testName() + law);
    const auto r = test::runBinary("mass_pulley_ilc", "--quiet --render none --check --controller " + law + " --out " + dir);
    EXPECT_EQ(r.code, verdict == "pass" ? 0 : 1) << law << "\n" << r.output;
    const auto s = readSummary(dir);
    const auto v = verdicts(s);
    ASSERT_EQ(v.count("reaches_theta_d"), 1u) << law;
    EXPECT_EQ(v.at("reaches_theta_d"), verdict) << law;
    for (const char* name : {"theta_iter", "v_iter", "iterations_to_converge", "steady_state_iterations"}) {
      ASSERT_EQ(v.count(name), 1u) << law << " " << name;
      EXPECT_EQ(v.at(name), "n/a") << law << " " << name;
    }
    EXPECT_TRUE(s["values"]["v_iter"].is_null()) << law;
  }
}

TEST(ControllerChoice, GainsTooWeakToSettleFailTheSetPointCheck) {
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("mass_pulley_pid", "--quiet --render none --check --controller computed_torque "
                                                    "--controller-set kp=0.01 --controller-set kd=0.2 --out " + dir);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_EQ(verdicts(readSummary(dir)).at("theta_reaches_theta_d"), "FAIL");
}

TEST(ControllerChoice, ADivergingControllerFailsThePlantChecksRatherThanSkippingThem) {
  // kd < 0: e'' - 50 e' + 25 e = 0 grows like e^(49.5 t) until the state is no longer finite.
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary("mass_pulley_pid", "--quiet --render none --controller computed_torque "
                                                    "--controller-set kd=-50 --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  const auto v = verdicts(s);
  ASSERT_EQ(v.count("theta_reaches_theta_d"), 1u) << s["checks"].dump();
  EXPECT_EQ(v.at("theta_reaches_theta_d"), "FAIL");
}

TEST(ControllerChoice, AConfigFilesControllerSection) {
  const std::string dir = freshDir(test::testName()), cfg = dir + ".yaml";
  std::ofstream(cfg) << "kp_n: 4\nkd_n: 4\ncontroller:\n  name: computed_torque\n  kp: 4\n  kd: [4, 4]\n";
  const auto r = test::runBinary("rp_task_frame_fl", "--quiet --render none --check --config " + cfg + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["controller"], "computed_torque");
  EXPECT_EQ(s["controller_params"]["kd"], nlohmann::json::array({4.0, 4.0}));
}

TEST(ControllerChoice, TheExercisesOwnLawIsBuiltThroughTheRegistryWithTheExercisesValues) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(test::runBinary("mass_pulley_pid", "--quiet --render none --set KI=25 --out " + dir).code, 0);
  const auto s = readSummary(dir);
  EXPECT_EQ(s["controller"], "pid");
  EXPECT_EQ(s["controller_source"], "exercise");
  EXPECT_EQ(s["controller_params"]["ki"], nlohmann::json::array({25.0}));
}

TEST(ControllerChoice, ListParamsShowsTheControllersParameters) {
  const auto own = test::runBinary("mass_pulley_pid", "--list-params");
  EXPECT_EQ(own.code, 0) << own.output;
  EXPECT_NE(own.output.find("Controller 'pid' (the exercise's own law"), std::string::npos) << own.output;
  EXPECT_NE(own.output.find("computed_torque"), std::string::npos) << "the registered controllers are listed";
  const auto other = test::runBinary("mass_pulley_pid", "--list-params --controller computed_torque --controller-set kp=9");
  EXPECT_EQ(other.code, 0) << other.output;
  EXPECT_NE(other.output.find("Controller 'computed_torque' (picked with --controller)"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("space"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("kp     9"), std::string::npos) << "the value in effect:\n" << other.output;
}

struct BadChoice {
  const char* scenario;
  const char* args;
  const char* message;
};

void PrintTo(const BadChoice& b, std::ostream* os) { *os << b.scenario << " " << b.args; }

class BadChoices : public ::testing::TestWithParam<BadChoice> {};
TEST_P(BadChoices, AreBadInputThatWritesNothing) {
  const BadChoice& b = GetParam();
  const std::string dir = freshDir(test::testName());
  const auto r = test::runBinary(b.scenario, std::string("--quiet --render none ") + b.args + " --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a refused run leaves no folder";
}
INSTANTIATE_TEST_SUITE_P(
    Cli, BadChoices,
    ::testing::Values(
        BadChoice{"rp_task_frame_fl", "--controller no_such", "unknown controller 'no_such' (registered: task_frame_fl"},
        BadChoice{"rp_task_frame_fl", "--controller pid", "pid needs a joint reference"},
        BadChoice{"task_priority_energy", "--controller computed_torque",
                  "computed_torque: the reference has 2 coordinate(s) and the plant actuates 3 dof(s)"},
        BadChoice{"energy_decay", "--controller computed_torque", "computed_torque needs a joint reference; this exercise's task states none"},
        BadChoice{"planar3r_task_frame", "--controller computed_torque",
                  "commands joint torques, but planar3r_task_frame's plant takes joint velocities"},
        BadChoice{"planar2r_circle", "--controller computed_torque", "commands joint torques, but planar2r_circle's plant takes joint velocities"},
        BadChoice{"mass_pulley_pid", "--controller-set ki=0", "'ki' of pid is the exercise's"},
        // The exercise's own key to use instead: by name, or the per-axis gain's components.
        BadChoice{"mass_pulley_pid", "--controller-set kp=5", "change it with --set KP=VALUE"},
        BadChoice{"rp_task_frame_fl", "--controller-set kd=5", "change it with --set kd_t=VALUE --set kd_n=VALUE"},
        BadChoice{"mass_pulley_pid", "--controller computed_torque --controller-set kp=1,2", "has 2 values, the task 1 axes"},
        BadChoice{"mass_pulley_pid", "--controller computed_torque --controller-set nope=1", "unknown parameter 'nope'; valid keys: kp, kd, space"},
        BadChoice{"ft_contact", "--controller pid", "has no controller"}),
    [](const auto& info) { return std::string(info.param.scenario) + "_" + test::argsName(info.param.args); });

}  // namespace
}  // namespace robosim::controller_choice_test
