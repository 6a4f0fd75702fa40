// Every scenario binary of the catalog, end to end, as a user runs it: the defaults pass every
// check, the final state matches the golden file, --help and --list-params work, renders are
// written, and bad input is refused with exit code 2 and nothing written.
//
// Golden files: scenarios/<scenario>/golden.json (final t, q, qd of the default run). Regenerate
// after an intended change with  ROBOSIM_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
#include <cctype>
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <iterator>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>

#include "scenarios/catalog.h"
#include "tests/support/scenario_names.h"
#include "tests/support/run_binary.h"
#include "tests/support/run_in_process.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::scenario_binaries_test {
namespace {

namespace fs = std::filesystem;
using test::freshDir;
using test::readSummary;
using test::runBinary;

class Each : public ::testing::TestWithParam<std::string> {};

// The suite's one default run of each scenario (test::defaultRun, a ctest fixture).
TEST_P(Each, DefaultsPassEveryCheckWithHonestCounts) {
  const std::string dir = test::defaultRun(GetParam());
  const auto s = readSummary(dir);
  EXPECT_EQ(s["scenario"], GetParam());
  EXPECT_EQ(s["status"], "ok");
  EXPECT_GE(s["checks"].size(), 4u);
  int passed = 0;
  for (const auto& c : s["checks"]) {
    EXPECT_FALSE(c["skipped"].get<bool>()) << "the defaults evaluate every check: " << c.dump();
    EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
    EXPECT_FALSE(c["source"].get<std::string>().empty()) << c.dump();
    passed += c["pass"].get<bool>();
  }
  EXPECT_EQ(s["counts"]["passed"], passed);
  EXPECT_EQ(s["counts"]["failed"], 0);
  EXPECT_EQ(s["counts"]["skipped"], 0);
  EXPECT_FALSE(s["values"].empty());
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_FALSE(fs::exists(dir + "/final.png")) << "--render none draws nothing";
}

TEST_P(Each, GoldenFinalState) {
  const auto fin = readSummary(test::defaultRun(GetParam()))["final"];
  ASSERT_TRUE(fin.contains("q")) << "no default run of " << GetParam();
  const std::string golden = std::string(ROBOSIM_SCENARIOS_DIR) + "/" + GetParam() + "/golden.json";
  if (std::getenv("ROBOSIM_UPDATE_GOLDEN")) {
    std::ofstream(golden) << fin.dump(2) << "\n";
    GTEST_SKIP() << "golden file rewritten: " << golden;
  }
  std::ifstream f(golden);
  ASSERT_TRUE(f) << "missing " << golden;
  const auto ref = nlohmann::json::parse(f);
  // Same code and libraries give the same bits; 1e-9 leaves room for another compiler's
  // floating-point contraction, far below any behavioural change.
  EXPECT_NEAR(fin["t"].get<double>(), ref["t"].get<double>(), 1e-12);
  for (const char* k : {"q", "qd"}) {
    ASSERT_EQ(fin[k].size(), ref[k].size());
    for (size_t i = 0; i < fin[k].size(); ++i) EXPECT_NEAR(fin[k][i].get<double>(), ref[k][i].get<double>(), 1e-9) << k;
  }
}

TEST_P(Each, HelpAndListParams) {
  const test::Result help = runBinary(GetParam(), "--help");
  EXPECT_EQ(help.code, 0);
  for (const char* s : {"--render", "--check", "Exit codes", "4 an output"}) EXPECT_NE(help.output.find(s), std::string::npos) << s;
  const test::Result list = runBinary(GetParam(), "--list-params");
  EXPECT_EQ(list.code, 0);
  for (const char* key : {"model", "controller_model", "q0", "qd0", "integrator", "timing", "control_period"}) {
    EXPECT_NE(list.output.find(key), std::string::npos) << key;
  }
}

TEST_P(Each, RendersPngPlotsAndMp4) {
  const std::string dir = freshDir(test::testName() + GetParam());
  const test::Result r = runBinary(GetParam(), "--quiet --render all --duration 0.3 --width 160 --height 120 --fps 10 --out " + dir);
  ASSERT_TRUE(r.code == 0) << r.output;
  const auto s = readSummary(dir);
  ASSERT_TRUE(s["outputs"].is_array());
  int plots = 0;
  for (const auto& f : s["outputs"]) {
    const std::string path = dir + "/" + f.get<std::string>();
    EXPECT_TRUE(fs::exists(path)) << path;
    EXPECT_GT(fs::file_size(path), 200u) << path;
    plots += f.get<std::string>().rfind("plots/", 0) == 0;
  }
  EXPECT_GE(plots, 2);
  for (const char* f : {"final.png", "rollout.mp4", "log.csv"}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_EQ(s["render_quality"], "final");
}

TEST(Scenarios, ADraftIsDrawnWithoutMultisamplingAndSaysSo) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render png --quality draft --duration 0.3 --width 160 --height 120 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(readSummary(dir)["render_quality"], "draft");
  EXPECT_GT(fs::file_size(dir + "/final.png"), 1000u);
}

struct BadInput {
  const char* name;
  std::string args;
  const char* message;  // must appear in the output
};

// Every bad input of the list below, on one scenario: refused with exit code 2 and a message that
// names the problem, nothing written. Run in the test process (test::runInProcess: the binary's
// own code path, refused before anything is simulated), one test per scenario.
class BadInputs : public ::testing::TestWithParam<std::string> {};

void replaceAll(std::string& s, const std::string& what, const std::string& with) {
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) s.replace(at, what.size(), with);
}

const std::vector<BadInput>& badInputs() {
  static const std::vector<BadInput> cases = {
      {"missing_model", "--set model=models/nope.xml", "model file not found: 'models/nope.xml'"},
      {"malformed_xml", "--set model={broken}", "Line number=3"},
      {"wrong_robot", "--set model={other_model}", "has nq = {other_nq}"},
      {"unknown_key", "--set kp=3", "unknown parameter 'kp'; valid keys:"},
      {"non_numeric", "--set q0=fast,0", "'fast' is not a number"},
      {"nan", "--set qd0=nan,0", "must be finite"},
      {"wrong_length", "--set q0={q0_long}", "parameter 'q0' needs {nq} numbers"},
      {"negative_dt", "--dt -0.001", "--dt must be a finite number > 0"},
      {"bad_render", "--render gif", "--render"},
      {"bad_quality", "--quality best", "--quality: best not in {draft,final}"},
      {"odd_width", "--width 641", "even"},
      {"unknown_flag", "--frobnicate", "frobnicate"},
      {"period_not_multiple", "--dt 0.001 --set timing=sampled --set control_period=0.0025", "must be a whole multiple of dt"},
      {"bad_integrator", "--set integrator=leapfrog", "is not one of rk4, euler"},
      {"missing_config", "--config /nonexistent/cfg.yaml", "cannot read config file"},
      {"nan_duration", "--duration nan", "--duration must be a finite number > 0 s"},
      {"nan_timeout", "--timeout nan", "--timeout must be a finite number > 0 s"},
      {"word_timeout", "--timeout soon", "--timeout must be a number of seconds: 'soon' is not a number"},
      {"hex_dt", "--dt 0x10", "--dt must be a number of seconds"},
      {"fractional_steps", "--dt 0.001 --duration 1.0005", "must be a whole multiple of --dt"},
      {"too_many_steps", "--dt 0.001 --duration 20000", "above the limit of 1e+07"},
      {"too_many_frames", "--dt 0.001 --render mp4 --duration 600 --fps 240", "frames"},
      {"long_period", "--set timing=sampled --set control_period=1000", "exceeds --duration"},
      {"period_without_sampling", "--set control_period=0.002", "control_period applies only with timing=sampled"},
      {"fifo_config", "--config {fifo}", "a FIFO, not a regular file"},
      {"nan_model", "--set model={nan_model}", "<body name=\"link1\">, pos=\"nan 0 0\" (line 1) holds a NaN"},
      {"kmsg_config", "--config /proc/kmsg", "cannot read config file '/proc/kmsg': a file of the kernel's"},
      {"mem_config", "--config /proc/self/mem", "cannot read config file '/proc/self/mem': a file of the kernel's"},
      {"sparse_config", "--config {sparse}", "larger than 1 MB (3221225472 bytes)"},
      {"kmsg_model", "--set model=/proc/kmsg", "cannot read model '/proc/kmsg': a file of the kernel's"},
      {"long_value", "--set q0={long}", "... (3000 characters)"},
      {"fraction_shown", "--dt 0.001 --duration 1.0000001", "1000.0001 steps"},
      {"few_frames", "--render mp4 --max-frames 10", "(about 0.33 s of rendering)"},
  };
  return cases;
}

// Placeholders in a case's arguments and message, per scenario: {broken} a malformed model file,
// {nan_model} a model with pos="nan 0 0" (MuJoCo only warns),
// written by the test itself (test processes run in parallel: each writes its own); {other_model}
// a model with another number of joints; {q0_long} a q0 one entry too long, {nq} its right length;
// {fifo} a named pipe (reading it would block forever); {sparse} a 3 GB sparse file; {long} a
// 3000-character number. /proc/kmsg blocks a reader and /proc/self/mem fails one: both are refused
// unread.
TEST_P(BadInputs, ExitTwoWithAClearMessageAndNothingWritten) {
  const std::string& scenario = GetParam();
  const size_t nq = scenarios::findScenario(scenario).make()->info().q0.size();
  const std::string broken = ::testing::TempDir() + "/robosim_broken_" + scenario + ".xml";
  std::ofstream(broken) << "<mujoco>\n<worldbody>\n<body name=\"link1\">\n</worldbody>\n</mujoco>\n";
  const std::string nan_model = ::testing::TempDir() + "/robosim_nan_" + scenario + ".xml";
  std::ofstream(nan_model) << "<mujoco><worldbody><body name=\"link1\" pos=\"nan 0 0\"><joint type=\"hinge\"/>"
                              "<geom size=\"0.1\" mass=\"1\"/></body></worldbody></mujoco>\n";
  std::string q0_long = "0";
  for (size_t i = 0; i < nq; ++i) q0_long += ",0";
  const std::string fifo = ::testing::TempDir() + "/robosim_fifo_" + scenario + ".yaml";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // 3 GB that take no disk: refused by its size, before a byte of it is read.
  const std::string sparse = ::testing::TempDir() + "/robosim_sparse_" + scenario + ".yaml";
  ASSERT_EQ(::truncate((std::ofstream(sparse), sparse.c_str()), 3LL << 30), 0);
  for (const BadInput& bad : badInputs()) {
    SCOPED_TRACE(std::string(bad.name) + ": " + bad.args);
    const std::string dir = freshDir(std::string("bad_") + scenario + bad.name);
    std::string args = bad.args, message = bad.message;
    replaceAll(args, "{broken}", broken);
    replaceAll(args, "{nan_model}", nan_model);
    replaceAll(args, "{other_model}", nq == 4 ? "models/rp_planar.xml" : "models/spatial4r.xml");
    replaceAll(message, "{other_nq}", nq == 4 ? "2" : "4");
    replaceAll(args, "{q0_long}", q0_long);
    replaceAll(args, "{fifo}", fifo);
    replaceAll(args, "{sparse}", sparse);
    replaceAll(args, "{long}", std::string(3000, '7'));
    replaceAll(message, "{nq} numbers", nq == 0 ? "no numbers" : std::to_string(nq) + " numbers");
    replaceAll(message, "{nq}", std::to_string(nq));
    const test::Result r = test::runInProcess(scenario, args + " --out " + dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir)) << "nothing may be written for bad input";
  }
  ::unlink(sparse.c_str());
}

// An option given an empty string (a script's unset variable) is refused, not taken as absent.
TEST(Scenarios, AnEmptyOptionIsRefusedNotIgnored) {
  for (const char* option : {"--config", "--duration", "--dt", "--controller", "--timeout"}) {
    const std::string dir = freshDir(std::string("empty_option") + option);
    const test::Result r = runBinary("rp_task_frame_fl", std::string("--quiet --render none ") + option + " '' --out " + dir);
    EXPECT_EQ(r.code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find(std::string(option) + " was given an empty string"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir));
  }
}

// One scenario's refusal through the binary itself, as a user meets it (the process, its exit code).
TEST(Scenarios, ABadInputIsRefusedByTheBinaryToo) {
  const std::string dir = freshDir("bad_binary");
  const test::Result r = runBinary("rp_task_frame_fl", "--set kp=3 --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'kp'; valid keys:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << "crashed: " << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

INSTANTIATE_TEST_SUITE_P(Catalog, BadInputs, ::testing::ValuesIn(test::scenarioNames()), [](const auto& info) { return info.param; });

INSTANTIATE_TEST_SUITE_P(Catalog, Each, ::testing::ValuesIn(test::scenarioNames()), [](const auto& info) { return info.param; });

// A reader of the progress that goes away (`| head -c 5`) does not end the run: it completes, whole.
TEST(Scenarios, AClosedStdoutDoesNotKillTheRun) {
  const std::string dir = freshDir("closed_stdout");
  const test::Result r = test::runCommand("bash -c '" + test::scenarioBinary("rp_task_frame_fl") +
                                          " --render none --out " + dir + " | head -c 5 > /dev/null; echo rc=${PIPESTATUS[0]}'");
  EXPECT_NE(r.output.find("rc=0"), std::string::npos) << r.output;
  EXPECT_EQ(readSummary(dir)["status"], "ok");
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
  EXPECT_FALSE(fs::exists(dir + "/.robosim-stage"));
}

// Over an earlier run, an output that cannot be written replaces nothing: the earlier run stays.
TEST(Scenarios, AnOutputFailureOverAnEarlierRunKeepsIt) {
  const std::string dir = freshDir("failure_keeps_earlier");
  ASSERT_EQ(runBinary("mass_pulley_pid", "--quiet --render none --out " + dir).code, 0);
  const std::string earlier = test::runCommand("cat " + dir + "/summary.json " + dir + "/log.csv | md5sum").output;
  fs::create_directories(dir + "/final.png/keep");  // the rerun's picture cannot go into place
  const test::Result r = runBinary("mass_pulley_pid", "--quiet --render png --width 160 --height 120 --set KP=50 --out " + dir);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("the earlier run in " + dir + " is kept"), std::string::npos) << r.output;
  EXPECT_EQ(test::runCommand("cat " + dir + "/summary.json " + dir + "/log.csv | md5sum").output, earlier);
  EXPECT_FALSE(fs::exists(dir + "/plots")) << "none of the failed rerun's files";
}

TEST(Scenarios, AnOutputThatCannotBeWrittenIsExitFourAndTheRestIsKept) {
  // final.png is taken by a folder: the picture fails, the plots, log and summary are written.
  const std::string dir = freshDir("blocked_png");
  fs::create_directories(dir + "/final.png/keep");
  const test::Result r = runBinary("mass_pulley_pid", "--quiet --render png --width 160 --height 120 --out " + dir);
  EXPECT_EQ(r.code, 4) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "output_failed");
  EXPECT_NE(s["error"].get<std::string>().find("final.png"), std::string::npos) << s["error"];
  EXPECT_EQ(s["counts"]["failed"], 0) << "the checks were still evaluated";
  EXPECT_TRUE(fs::exists(dir + "/plots/theta.png"));
  EXPECT_TRUE(fs::exists(dir + "/log.csv"));
}

TEST(Scenarios, ARerunRemovesTheEarlierRunsPlotsButNotAUsersFiles) {
  const std::string dir = freshDir("stale_plots");
  ASSERT_EQ(runBinary("rp_task_frame_fl", "--quiet --render png --width 160 --height 120 --out " + dir).code, 0);
  ASSERT_TRUE(fs::exists(dir + "/plots/task_error.png"));
  ASSERT_TRUE(fs::exists(dir + "/report.html")) << "a run with renders writes its page";
  {
    // Named after its output folder, not the staging folder the page was written in.
    std::ifstream page(dir + "/report.html");
    const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
    const std::string name = fs::path(dir).lexically_normal().filename().string();
    EXPECT_NE(html.find("data-run=\"" + name + "\""), std::string::npos) << name;
    EXPECT_EQ(html.find("robosim-stage"), std::string::npos);
    // Its links resolve from there: the model file (written from the staging folder, one level deeper).
    const std::string before = "<dd><a href=\"";
    const size_t at = html.find(before);
    ASSERT_NE(at, std::string::npos) << "the model is linked";
    const std::string href = html.substr(at + before.size(), html.find('"', at + before.size()) - at - before.size());
    EXPECT_TRUE(fs::exists(fs::path(dir) / href)) << href;
  }
  std::ofstream(dir + "/plots/my_notes.png") << "a user's file";
  // The rerun writes no plots: the earlier run's go, the user's stays.
  ASSERT_EQ(runBinary("rp_task_frame_fl", "--quiet --render none --out " + dir).code, 0);
  EXPECT_FALSE(fs::exists(dir + "/plots/task_error.png"));
  EXPECT_FALSE(fs::exists(dir + "/report.html")) << "the earlier run's page goes with its files";
  EXPECT_TRUE(fs::exists(dir + "/plots/my_notes.png"));
  EXPECT_FALSE(fs::exists(dir + "/summary.json.tmp"));
}

// A folder of the user's under robosim's names (no run of robosim's in it): nothing is deleted, not even
// the files a --render none run would not write; the run is refused, naming one. A FIFO as
// summary.json does not hold the run in open(): refused at once, the FIFO left as it was.
TEST(Scenarios, AFolderOfTheUsersFilesUnderOutputNamesIsRefusedAndKept) {
  const std::string dir = freshDir("users_names");
  fs::create_directories(dir);
  for (const char* name : {"final.png", "rollout.mp4", "report.html", "log.csv"}) std::ofstream(dir + "/" + name) << "mine: " << name;
  test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is not a robosim run's output (the folder holds no robosim run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("move it away, or choose another --out"), std::string::npos) << r.output;
  for (const char* name : {"final.png", "rollout.mp4", "report.html", "log.csv"}) {
    std::ifstream f(dir + "/" + name);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, std::string("mine: ") + name);
  }
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));

  const std::string fifo_dir = freshDir("fifo_summary");
  fs::create_directories(fifo_dir);
  ASSERT_EQ(::mkfifo((fifo_dir + "/summary.json").c_str(), 0644), 0);
  // timeout: before the fix the run waited in open() for ever.
  r = test::runCommand("timeout 20 " + test::scenarioBinary("rp_task_frame_fl") + " --quiet --render none --out " + fifo_dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json' is a special file (a FIFO)"), std::string::npos) << r.output;
  struct stat st {};
  EXPECT_TRUE(::lstat((fifo_dir + "/summary.json").c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
  EXPECT_FALSE(fs::exists(fifo_dir + "/log.csv"));
}

// A SIGINT that arrives during the commit (issue 36, item 13; strace sends it at the commit's second
// rename, after the commit point): the folder holds the whole new run, and the exit code is still 130.
TEST(Scenarios, ASignalDuringTheCommitLeavesTheWholeRunAndExits130) {
  const std::string dir = freshDir("signal_in_commit");
  const std::string renames = "rename,renameat,renameat2";
  const test::Result r = test::runCommand("strace -f -qq -o /dev/null -e trace=" + renames + " -e inject=" + renames +
                                          ":signal=INT:when=2 " + test::scenarioBinary("rp_task_frame_fl") +
                                          " --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGINT after the run was written: " + dir + " holds the whole run"), std::string::npos)
      << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "ok");
  for (const auto& f : s["outputs"]) EXPECT_TRUE(fs::exists(dir + "/" + f.get<std::string>())) << f;
}

TEST(Scenarios, AModelPathThatIsNotUtf8StillGivesAValidSummary) {
  const fs::path base = freshDir("not_utf8");
  const fs::path odd = base / std::string("bad\xff");  // a byte no UTF-8 text has
  fs::create_directories(odd);
  fs::copy_file("models/rp_planar.xml", odd / "m.xml");  // tests run in the source root
  const std::string dir = (base / "out").string();
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --set model='" + (odd / "m.xml").string() + "' --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);  // parses: valid JSON
  EXPECT_NE(s["model"].get<std::string>().find("bad\xef\xbf\xbd"), std::string::npos) << "U+FFFD in place of the byte";
}

// Starts a scenario through the shell, returns its stream (its output, then "rc=N").
FILE* startRun(const std::string& name, const std::string& args) {
  return popen(("sh -c '" + test::scenarioBinary(name) + " " + args + "; echo rc=$?' 2>&1").c_str(), "r");
}

// The pid in the folder's lock file once it differs from `not_pid` (the run that holds it now).
std::string lockHolder(const std::string& dir, const std::string& not_pid) {
  for (int i = 0; i < 500; ++i) {
    std::string pid;
    std::ifstream(dir + "/.robosim.lock") >> pid;
    if (!pid.empty() && pid != not_pid) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

TEST(Scenarios, ASecondRunIntoABusyFolderIsRefusedOrWaits) {
  const std::string dir = freshDir("busy");
  // A long first run in the background; its pid appears in the lock file once it holds the lock.
  FILE* first = startRun("mass_pulley_pid", "--quiet --render none --duration 400 --out " + dir);
  ASSERT_NE(first, nullptr);
  const std::string pid = lockHolder(dir, "");
  ASSERT_FALSE(pid.empty()) << "the first run never took the lock";
  const test::Result busy = runBinary("rp_task_frame_fl", "--quiet --render none --out " + dir);
  EXPECT_EQ(busy.code, 2) << busy.output;
  EXPECT_NE(busy.output.find("is in use by another run (pid " + pid + ")"), std::string::npos) << busy.output;
  // A run with --wait waits while the first holds the lock; once the first ends (stopped here with
  // SIGTERM rather than waited for), the waiting run writes its own files.
  test::Result waited{-1, ""};
  std::thread waiter([&] { waited = runBinary("rp_task_frame_fl", "--quiet --render none --wait --out " + dir); });
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  EXPECT_FALSE(fs::exists(dir + "/summary.json")) << "the waiting run wrote while the first still held the lock";
  ::kill(std::stoi(pid), SIGTERM);
  std::string out;
  char line[512];
  while (fgets(line, sizeof(line), first)) out += line;
  pclose(first);
  EXPECT_NE(out.find("rc=143"), std::string::npos) << out;
  waiter.join();
  EXPECT_EQ(waited.code, 0) << waited.output;
  EXPECT_EQ(readSummary(dir)["scenario"], "rp_task_frame_fl") << "the waiting run wrote after the first";
  EXPECT_GT(fs::file_size(dir + "/log.csv"), 0u);
}

TEST(Scenarios, ASummaryPathTakenByAFolderIsExitFourNotACrash) {
  const std::string dir = freshDir("summary_is_a_folder");
  fs::create_directories(dir + "/summary.json/keep");
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("summary.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/summary.json.tmp"));
}

TEST(Scenarios, ALogAboveTheSizeLimitIsRefusedBeforeRunning) {
  // 8e6 steps is under the step limit, but its log.csv would be several GB.
  const std::string dir = freshDir("huge_log");
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --dt 1e-6 --duration 8 --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("log.csv would be about"), std::string::npos) << r.output;
  // 8e6 + 1 rows x 27 columns (19 logged, 8 derived) x 22 bytes = 4.75 GB: every 3rd row fits in 2 GB.
  EXPECT_NE(r.output.find("(27 columns)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--log-every 3 (or more)"), std::string::npos) << "says how to proceed: " << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "nothing written";
}

TEST(Scenarios, EachCostLimitHasItsWayThrough) {
  // Past the limit's check the run meets the next one, an output folder that cannot be made: that
  // message instead of the limit's proves the way through, without paying for the run.
  const fs::path base = freshDir("cost_ways");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const std::string out = " --quiet --out " + (base / "file" / "sub").string();
  struct Way {
    std::string limit, through, refused;
  };
  for (const Way& w : {Way{"--render none --dt 1e-6 --duration 8", "--log-every 100", "log.csv would be about"},
                       Way{"--render none --dt 1e-6 --duration 8", "--force", "log.csv would be about"},
                       Way{"--render none --duration 11000", "--force", "above the limit of 1e+07"},
                       Way{"--render mp4 --duration 600 --fps 240", "--max-frames 200000", "frames"}}) {
    const test::Result refused = runBinary("rp_task_frame_fl", w.limit + out);
    EXPECT_EQ(refused.code, 2) << refused.output;
    EXPECT_NE(refused.output.find(w.refused), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find(w.through.substr(0, w.through.find(' '))), std::string::npos)
        << "the message names " << w.through << ": " << refused.output;
    const test::Result through = runBinary("rp_task_frame_fl", w.limit + " " + w.through + out);
    EXPECT_EQ(through.code, 2) << through.output;
    EXPECT_NE(through.output.find("cannot create output folder"), std::string::npos) << w.through << ": " << through.output;
  }
}

TEST(Scenarios, ARunThatCannotFitInMemoryIsRefusedEvenWithForce) {
  const std::string dir = freshDir("memory_limit");
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --force --duration 1e300 --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("of logs in memory"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Scenarios, LogEveryKeepsEveryNthStepAndEachTrialsLastRow) {
  const std::string dir = freshDir("log_every");
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render none --check --log-every 7 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = test::readCsvColumns(dir + "/log.csv", {"t"})[0];
  ASSERT_EQ(t.size(), 3000u / 7 + 2) << "rows 0, 7, ..., 2996 and the last, 3000";
  EXPECT_NEAR(t[1], 0.007, 1e-12);
  EXPECT_NEAR(t.back(), 3.0, 1e-12);
  const auto s = readSummary(dir);
  EXPECT_EQ(s["log_every"], 7);
  EXPECT_EQ(s["steps"], 3000) << "the checks used every step";
}

// SIGINT while the checks' reruns simulate: heeded there (the rerun polls it as the run does), and
// the summary names the phase.
TEST(Scenarios, SigintWhileEvaluatingStopsTheRerunsAndSaysSo) {
  const std::string dir = freshDir("sigint_evaluating");
  FILE* p = startRun("polar2r_adaptive", "--render none --dt 2.5e-4 --duration 40 --out " + dir);
  ASSERT_NE(p, nullptr);
  const std::string pid = lockHolder(dir, "");
  ASSERT_FALSE(pid.empty());
  std::string out;
  char line[512];
  while (fgets(line, sizeof(line), p)) {
    out += line;
    if (out.find("evaluating the checks") != std::string::npos) break;
  }
  ::kill(std::stoi(pid), SIGINT);
  while (fgets(line, sizeof(line), p)) out += line;
  pclose(p);
  EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "interrupted") << s.dump();
  EXPECT_EQ(s["error"], "interrupted by SIGINT while evaluating the checks") << s.dump();
  EXPECT_TRUE(fs::exists(dir + "/log.csv")) << "the completed simulation's log is kept";
}

TEST(Scenarios, SigtermWhileRenderingLeavesAWholeInterruptedRunWithAPlayableVideo) {
  const std::string dir = freshDir("sigterm");
  ASSERT_EQ(runBinary("mass_pulley_pid", "--quiet --render png --width 160 --height 120 --out " + dir).code, 0);
  std::string first;
  std::ifstream(dir + "/.robosim.lock") >> first;
  // A long run with a long video; SIGTERM once it renders.
  FILE* p = startRun("mass_pulley_pid", "--render all --width 320 --height 240 --duration 30 --out " + dir);
  ASSERT_NE(p, nullptr);
  const std::string pid = lockHolder(dir, first);
  ASSERT_FALSE(pid.empty());
  std::string out;
  char line[512];
  while (fgets(line, sizeof(line), p)) {
    out += line;
    if (out.find("rendering rollout.mp4") != std::string::npos) break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(std::stoi(pid), SIGTERM);
  while (fgets(line, sizeof(line), p)) out += line;
  pclose(p);
  EXPECT_NE(out.find("rc=143"), std::string::npos) << out;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "interrupted") << s.dump();
  EXPECT_NE(s["error"].get<std::string>().find("SIGTERM"), std::string::npos);
  // One run's files: the interrupted one's; the earlier run's plots and picture are gone.
  for (const auto& f : s["outputs"]) EXPECT_TRUE(fs::exists(dir + "/" + f.get<std::string>())) << f;
  EXPECT_FALSE(fs::exists(dir + "/final.png"));
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string(), ".robosim-stage") << "staging folder left: " << e.path();
  }
  // The video of what was rendered plays.
  FILE* probe = popen(("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 " +
                       dir + "/rollout.mp4").c_str(), "r");
  char buf[64] = {0};
  ASSERT_NE(fgets(buf, sizeof(buf), probe), nullptr);
  pclose(probe);
  EXPECT_GT(std::atoi(buf), 0) << "frames in rollout.mp4";
}

TEST(Scenarios, SigintWhileSimulatingKeepsTheLogAndSaysInterrupted) {
  const std::string dir = freshDir("sigint");
  FILE* p = startRun("mass_pulley_pid", "--quiet --render all --width 160 --height 120 --duration 400 --out " + dir);
  ASSERT_NE(p, nullptr);
  const std::string pid = lockHolder(dir, "");
  ASSERT_FALSE(pid.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(std::stoi(pid), SIGINT);
  std::string out;
  char line[512];
  while (fgets(line, sizeof(line), p)) out += line;
  pclose(p);
  EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_LT(s["final"]["t"].get<double>(), 400);
  // The log ends with a whole row.
  std::ifstream log(dir + "/log.csv");
  std::string all((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.back(), '\n');
}

TEST(Scenarios, AnEmptyOutIsRefused) {
  const test::Result r = runBinary("mass_pulley_pid", "--quiet --render none --out ''");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out must name a folder"), std::string::npos) << r.output;
}

TEST(Scenarios, UnwritableOutIsExitTwo) {
  const fs::path base = freshDir("unwritable");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const test::Result r = runBinary("mass_pulley_pid", "--quiet --render none --out " + (base / "file" / "sub").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
}

TEST(Scenarios, AFailedWriteProbeLeavesNoFoldersBehind) {
  // A file-size limit of 0 blocks: the folders can be made, the probe's one byte cannot be written.
  const fs::path base = freshDir("probe_fails");
  fs::create_directories(base);
  const fs::path out = base / "new" / "deeper";
  const test::Result r =
      test::runCommand("ulimit -f 0 && " + test::scenarioBinary("mass_pulley_pid") + " --quiet --render none --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is not writable: File too large"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(base / "new")) << "the folders the refused run created are removed";
  EXPECT_TRUE(fs::exists(base)) << "a folder that existed before stays";
}

TEST(Scenarios, AFileSizeLimitIsAnOutputErrorWithItsReasonNotACrash) {
  // 64 blocks of 512 bytes: the probe is written, log.csv (300 kB) is not.
  const std::string dir = freshDir("file_size_limit");
  const test::Result r =
      test::runCommand("ulimit -f 64 && " + test::scenarioBinary("rp_task_frame_fl") + " --quiet --render none --out " + dir);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("log.csv"), std::string::npos) << r.output;
  EXPECT_EQ(readSummary(dir)["status"], "output_failed");
}

TEST(Scenarios, DivergenceNeverRewritesHistory) {
  // The reproduction: an absurd initial speed. The log only moves forward in time, its last
  // row is the last finite state, and summary.json's final is that row.
  const std::string dir = freshDir("diverges");
  const test::Result r = runBinary("rp_task_frame_fl", "--quiet --render png --set qd0=1e150,1e150 --out " + dir);
  EXPECT_EQ(r.code, 3) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["status"], "simulation_failed");
  const auto cols = test::readCsvColumns(dir + "/log.csv", {"t", "q1", "q2", "q1_dot", "q2_dot"});
  ASSERT_FALSE(cols[0].empty());
  for (size_t k = 1; k < cols[0].size(); ++k) EXPECT_GT(cols[0][k], cols[0][k - 1]) << "row " << k;
  for (const auto& c : cols) EXPECT_TRUE(std::isfinite(c.back()));
  EXPECT_EQ(s["final"]["t"].get<double>(), cols[0].back());
  EXPECT_EQ(s["final"]["qd"][0].get<double>(), cols[3].back());
  EXPECT_TRUE(fs::exists(dir + "/final.png"));
}

// A copy of a model file with one text replaced, under the test temp dir.
std::string editedModel(const std::string& model, const std::string& what, const std::string& with, const std::string& as) {
  std::ifstream in(model);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what << " not in " << model;
  if (at != std::string::npos) text.replace(at, what.size(), with);
  // One file per test: test processes run side by side, and a file another one is rewriting is half
  // there (the same rp_reversed.xml for three tests failed one of them now and then).
  std::string name = test::testName();
  std::replace(name.begin(), name.end(), '/', '_');
  const std::string path = ::testing::TempDir() + "/robosim_" + name + "_" + as;
  std::ofstream(path) << text;
  return path;
}

struct WrongPlane {
  const char* scenario;
  const char* model;  // a model file, or "rp_reversed" / "rp_slide_reversed" / "rp_gravity_in_plane" /
                      // "elastic_horizontal" (edited copies)
  const char* key = "model";
  const char* message = "joint 'q1' (hinge) has the world axis";
};
void PrintTo(const WrongPlane& w, std::ostream* os) { *os << w.scenario << " --set " << w.key << "=" << w.model; }
class WrongPlanes : public ::testing::TestWithParam<WrongPlane> {};

TEST_P(WrongPlanes, ARobotInAnotherPlaneIsBadInputNamingTheJointAndAxis) {
  const WrongPlane& w = GetParam();
  std::string model = w.model;
  const std::string vertical_quat = " quat=\"0.7071067811865476 0.7071067811865476 0 0\"";
  if (model == "rp_reversed") {
    model = editedModel("models/rp_planar.xml", "axis=\"0 0 1\"", "axis=\"0 0 -1\"", "rp_reversed.xml");
  } else if (model == "rp_slide_reversed") {
    model = editedModel("models/rp_planar.xml", "axis=\"1 0 0\"", "axis=\"-1 0 0\"", "rp_slide_reversed.xml");
  } else if (model == "rp_gravity_in_plane") {
    model = editedModel("models/rp_planar.xml", "gravity=\"0 0 -9.81\"", "gravity=\"0 -9.81 0\"", "rp_gravity.xml");
  } else if (model == "elastic_horizontal") {
    model = editedModel("models/elastic_joint_2r.xml", vertical_quat, "", "elastic_horizontal.xml");
  }
  const std::string dir = freshDir(std::string("plane_") + w.scenario + "_" + w.key);
  const test::Result r = runBinary(w.scenario, std::string("--quiet --set ") + w.key + "=" + model + " --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  const std::string which = std::string(std::string(w.key) == "model" ? "the plant's " : "the controller model's ") + w.message;
  EXPECT_NE(r.output.find(which), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

INSTANTIATE_TEST_SUITE_P(
    Planar, WrongPlanes,
    ::testing::Values(WrongPlane{"rp_task_frame_fl", "rp_reversed"}, WrongPlane{"rp_task_frame_fl", "rp_reversed", "controller_model"},
                      WrongPlane{"rp_task_frame_fl", "rp_slide_reversed", "model", "joint 'q2' has the axis (-1, 0, 0) in its body"},
                      WrongPlane{"rp_min_time", "rp_gravity_in_plane", "model", "gravity (0, -9.81, 0) m/s^2 has 9.81 m/s^2 within the plane"},
                      WrongPlane{"rp_min_time", "rp_reversed"}, WrongPlane{"planar2r_circle", "models/planar2r_vertical.xml"},
                      WrongPlane{"planar3r_joint_range", "models/planar3r_vertical.xml"},
                      WrongPlane{"planar3r_task_frame", "models/planar3r_vertical.urdf"},
                      WrongPlane{"energy_decay", "models/planar3r.xml"}, WrongPlane{"task_priority_energy", "models/planar3r.urdf"},
                      WrongPlane{"elastic_joint_energy", "elastic_horizontal"}),
    [](const auto& info) {
      std::string n = std::string(info.param.scenario) + "_" + info.param.key + "_" + info.param.model;
      for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

}  // namespace
}  // namespace robosim::scenario_binaries_test
