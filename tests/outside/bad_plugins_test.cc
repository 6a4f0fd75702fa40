// Bad plug-ins are bad input, never a crash of ours (core/plugin.h): what cannot be loaded or does
// not fit the exercise is exit 2 with a message that names the file and the problem, and nothing is
// written; what fails during the run is exit 3 with the usual simulation_failed outputs; a compute()
// that allocates is reported, not refused.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/outside/outside.h"
#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

namespace robosim::outside_test {
namespace {

namespace fs = std::filesystem;

struct Refusal {
  std::string label;       // the test's name
  std::string controller;  // the --controller argument (and any --controller-set)
  std::string message;     // what the error must say
};

std::ostream& operator<<(std::ostream& os, const Refusal& r) { return os << r.label; }

class BadPlugIn : public ::testing::TestWithParam<Refusal> {};

TEST_P(BadPlugIn, IsRefusedAsBadInputAndWritesNothing) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("mass_pulley_pid --controller " + GetParam().controller + " --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a refused run writes nothing";
}

// Files made by the test: a text file named like a library, and a folder.
std::string notALibrary() {
  const std::string f = outsideDir() + "/work/not_a_library.so";
  fs::create_directories(outsideDir() + "/work");
  std::ofstream(f) << "this is text, not ELF\n";
  return f;
}

INSTANTIATE_TEST_SUITE_P(
    Loading, BadPlugIn,
    ::testing::Values(Refusal{"missing_file", outsideDir() + "/plugins/libno_such_plugin.so", "libno_such_plugin.so' not found"},
                      Refusal{"text_file", notALibrary(), "is not a shared library that can be loaded"},
                      Refusal{"folder", outsideDir() + "/plugins", "is a folder, not a shared library"},
                      Refusal{"missing_symbol", plugin("no_factory"), "exports no robosim_controller_plugin"},
                      Refusal{"wrong_abi", plugin("wrong_abi"), "was built for plug-in interface version 42; this robosim has version 2"},
                      Refusal{"describe_throws", plugin("describe_throws"), "robosim_controller_plugin() threw: an exception that is not a std::exception"},
                      Refusal{"implements_no_law", plugin("not_a_law"), "says it implements 'no_such_law', which is no registered law"}),
    test::NamedByPrinted());

INSTANTIATE_TEST_SUITE_P(
    Configuring, BadPlugIn,
    ::testing::Values(Refusal{"factory_throws", plugin("faulty") + " --controller-set fault=make", "its factory threw: the factory fails on purpose"},
                      Refusal{"factory_throws_int", plugin("faulty") + " --controller-set fault=make_int", "its factory threw: an exception that is not a std::exception"},
                      Refusal{"configure_throws", plugin("faulty") + " --controller-set fault=configure", "configure() threw: configure() refuses this model on purpose"},
                      Refusal{"reset_throws", plugin("faulty") + " --controller-set fault=reset", "reset() threw: reset() fails on purpose"},
                      Refusal{"wrong_command_kind", plugin("faulty") + " --controller-set kind=velocity", "commands joint velocities, but mass_pulley_pid's plant takes joint torques"},
                      Refusal{"wrong_command_size", plugin("faulty") + " --controller-set fault=resize_command", "compute() resized the command to 3 entries; the exercise has 2"},
                      Refusal{"unknown_parameter", plugin("faulty") + " --controller-set no_such_key=1", "no_such_key"}),
    test::NamedByPrinted());

struct Failure {
  std::string fault;
  std::string error;  // what summary.json's error says
};

std::ostream& operator<<(std::ostream& os, const Failure& f) { return os << f.fault; }

class FailingPlugIn : public ::testing::TestWithParam<Failure> {};

TEST_P(FailingPlugIn, IsASimulationFailureWithWhatWasComputedWritten) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("mass_pulley_pid --controller " + plugin("faulty") + " --controller-set fault=" + GetParam().fault +
                              " --duration 0.5 --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  const auto s = test::readSummary(dir);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_NE(s["error"].get<std::string>().find(GetParam().error), std::string::npos) << s["error"];
  EXPECT_EQ(s["plugin"]["name"], "faulty");
  EXPECT_TRUE(fs::exists(dir + "/log.csv")) << "what was computed is written";
}

INSTANTIATE_TEST_SUITE_P(
    Running, FailingPlugIn,
    ::testing::Values(Failure{"compute", "compute() threw: compute() fails on purpose at t >= 0.1 s"},
                      Failure{"compute_int", "compute() threw: an exception that is not a std::exception"},
                      Failure{"end_trial", "endTrial() threw: endTrial() fails on purpose"},
                      Failure{"nan_command", "produced a non-finite command at t = 0.1 s"},
                      Failure{"nan_state", "produced a non-finite state derivative at t = 0.1 s"}),
    test::NamedByPrinted());

// A plug-in that never returns (issue 36, item 4). The documented signals end the run within 2 s
// whatever its code does: exit 130/143, the log up to the last finished step, an interrupted summary
// that says why; --timeout S likewise (exit 124, status timed_out). One stuck in configure() is ended
// with nothing written.
std::string singleQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Hang {
  std::string label, fault, stop;  // stop: "INT", "TERM" or "timeout"
  int code;
  std::string status;
};
std::ostream& operator<<(std::ostream& os, const Hang& h) { return os << h.label; }
class HangingPlugIn : public ::testing::TestWithParam<Hang> {};

TEST_P(HangingPlugIn, IsEndedWithinTwoSecondsAndWrittenUpToItsLastStep) {
  const Hang& h = GetParam();
  const std::string dir = test::freshDir(test::testName());
  const std::string run = "'" + installedRobosim() + "' mass_pulley_pid --controller " + plugin("faulty") +
                          " --controller-set fault=" + h.fault + " --duration 5 --render all --width 64 --height 48 --quiet --out " + dir;
  // The run started in the background, stopped after 0.5 s (by the signal, or by its own --timeout),
  // and the seconds from then to its end measured.
  const std::string script = h.stop == "timeout"
      ? "s=$(date +%s.%N); " + run + " --timeout 0.5; rc=$?; echo rc=$rc took=$(echo \"$(date +%s.%N) - $s - 0.5\" | bc)"
      : run + " & pid=$!; sleep 0.5; s=$(date +%s.%N); kill -" + h.stop + " $pid; wait $pid; rc=$?; "
              "echo rc=$rc took=$(echo \"$(date +%s.%N) - $s\" | bc)";
  const auto r = test::runCommand("timeout 30 bash -c " + singleQuoted(script));
  ASSERT_NE(r.output.find("rc=" + std::to_string(h.code) + " "), std::string::npos) << r.output;
  const double took = std::stod(r.output.substr(r.output.find("took=") + 5));
  EXPECT_LT(took, 2.0) << "the run took " << took << " s to end after it was asked to\n" << r.output;
  if (h.status.empty()) {
    EXPECT_FALSE(fs::exists(dir)) << "a run stopped while configuring writes nothing";
    return;
  }
  const auto s = test::readSummary(dir);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["status"], h.status);
  EXPECT_NE(s["error"].get<std::string>().find("the controller plug-in did not return within 1.5 s"), std::string::npos) << s["error"];
  EXPECT_GE(s["final"]["t"].get<double>(), 0.09) << "the log up to the step where compute() hung (t >= 0.1 s)";
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_FALSE(fs::exists(dir + "/rollout.mp4")) << "an interrupted run draws nothing";
  EXPECT_FALSE(fs::exists(dir + "/.robosim-stage")) << "the staging folder is not left behind";
}

INSTANTIATE_TEST_SUITE_P(
    Stopping, HangingPlugIn,
    ::testing::Values(Hang{"sigint_in_compute", "hang", "INT", 130, "interrupted"},
                      Hang{"sigterm_in_compute", "hang", "TERM", 143, "interrupted"},
                      Hang{"timeout_in_compute", "hang", "timeout", 124, "timed_out"},
                      Hang{"sigint_in_configure", "hang_configure", "INT", 130, ""}),
    test::NamedByPrinted());

// The same plug-in in a sweep: SIGINT ends it within 2 s with the rows finished so far (none here:
// every run hangs) and sweep.json saying it was interrupted; --resume runs the rest.
TEST(HangingPlugIn, ASweepIsEndedWithinTwoSecondsWithItsFinishedRows) {
  const std::string dir = test::freshDir(test::testName());
  const std::string sweep = "'" + outsideDir() + "/prefix/bin/robosim-sweep' mass_pulley_pid --grid KP=20,40 --controller " +
                            plugin("faulty") + " --controller-set fault=hang --duration 5 --jobs 2 --quiet --out " + dir;
  const std::string script = sweep + " & pid=$!; sleep 0.5; s=$(date +%s.%N); kill -INT $pid; wait $pid; rc=$?; "
                             "echo rc=$rc took=$(echo \"$(date +%s.%N) - $s\" | bc)";
  const auto r = test::runCommand("timeout 30 bash -c " + singleQuoted(script));
  ASSERT_NE(r.output.find("rc=130 "), std::string::npos) << r.output;
  EXPECT_LT(std::stod(r.output.substr(r.output.find("took=") + 5)), 2.0) << r.output;
  EXPECT_NE(r.output.find("a run did not return within 1.5 s"), std::string::npos) << r.output;
  const nlohmann::json record = nlohmann::json::parse(test::runCommand("cat '" + dir + "/sweep.json'").output, nullptr, false);
  ASSERT_TRUE(record.is_object()) << r.output;
  EXPECT_EQ(record["interrupted_by"], "SIGINT");
  EXPECT_EQ(record["complete"], false);
  EXPECT_TRUE(fs::exists(dir + "/sweep.csv"));
}

// A plug-in that calls exit(0) (issue 36, item 10) does not make robosim report success: in compute(),
// a simulation failure written up to the step (exit 3, the summary says so); in configure(), bad input
// with nothing written (exit 2). Over an earlier run, the folder then holds the failed run, whole.
TEST(ExitingPlugIn, IsAFailureThatSaysSoNotASilentSuccess) {
  const std::string dir = test::freshDir(test::testName());
  ASSERT_EQ(runInstalled("mass_pulley_pid --duration 0.5 --quiet --render none --out " + dir).code, 0);
  const std::string run = "mass_pulley_pid --controller " + plugin("faulty") + " --duration 0.5 --quiet --render all --width 64 --height 48 ";
  auto r = runInstalled(run + "--controller-set fault=exit --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  EXPECT_NE(s["error"].get<std::string>().find("a controller plug-in called exit()"), std::string::npos) << s["error"];
  EXPECT_EQ(s["plugin"]["name"], "faulty") << "the folder holds the new, failed run";
  EXPECT_NEAR(s["final"]["t"].get<double>(), 0.1, 0.002);
  EXPECT_FALSE(fs::exists(dir + "/.robosim-stage"));

  const std::string fresh = test::freshDir(test::testName() + "_configure");
  r = runInstalled(run + "--controller-set fault=exit_configure --out " + fresh);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("a controller plug-in called exit() (a plug-in must return, or throw) while it was loaded or configured"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fresh)) << "nothing is written";
}

TEST(AllocatingPlugIn, IsReportedWithACountNotRefused) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("mass_pulley_pid --controller " + plugin("faulty") +
                              " --controller-set fault=allocate --duration 0.5 --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto s = test::readSummary(dir);
  const long calls = s["plugin"]["compute_calls"].get<long>();
  EXPECT_GT(calls, 1000);
  // One std::vector per call, as the conformance test counts ours (malloc and its kin, this thread).
  EXPECT_EQ(s["plugin"]["compute_allocations"].get<long>(), calls);
  bool noted = false;
  for (const auto& n : s["notes"]) noted = noted || n.get<std::string>().find("compute() allocated on the heap") != std::string::npos;
  EXPECT_TRUE(noted) << s["notes"];
}

TEST(AllocatingPlugIn, ANonAllocatingOneCountsZero) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("mass_pulley_pid --controller " + plugin("faulty") + " --duration 0.5 --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(test::readSummary(dir)["plugin"]["compute_allocations"], 0);
}

}  // namespace
}  // namespace robosim::outside_test
