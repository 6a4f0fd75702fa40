// build/tools/sweep as a user runs it: the same table for any --jobs, runs that fail as rows, bad
// grids refused before any run, an interrupted sweep keeping whole rows and --resume completing it
// to the table an uninterrupted sweep writes.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweep/sweep_table.h"
#include "tests/sweep/sweep_csv.h"
#include "tests/support/run_binary.h"

namespace robosim::sweep_tool_test {
namespace {

namespace fs = std::filesystem;

std::string sweepTool() { return std::string(ROBOSIM_BINARY_DIR) + "/tools/sweep"; }

test::Result sweepRun(const std::string& args) { return test::runCommand("'" + sweepTool() + "' " + args); }

std::vector<std::vector<std::string>> table(const std::string& path) { return test::sweepTableWithoutTiming(path); }

std::string column(const std::vector<std::vector<std::string>>& t, size_t row, const std::string& name) {
  for (size_t i = 0; i < t.front().size(); ++i) {
    if (t.front()[i] == name) return t.at(row).at(i);
  }
  return "(no column " + name + ")";
}

const char* kGrid = "mass_pulley_pid --grid KP=20:80:4 --grid KI=10,40 --duration 2 --quiet";

TEST(Sweep, TheTableIsTheSameForAnyNumberOfThreads) {
  const std::string one = test::freshDir(test::testName() + "_1"), two = test::freshDir(test::testName() + "_2");
  const auto a = sweepRun(std::string(kGrid) + " --jobs 1 --out " + one);
  const auto b = sweepRun(std::string(kGrid) + " --jobs 2 --out " + two);
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const auto ta = table(one + "/sweep.csv"), tb = table(two + "/sweep.csv");
  ASSERT_EQ(ta.size(), 9u) << "a header and 8 rows";
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(ta.front()[0], "index");
  EXPECT_EQ(ta.front()[1], "KP");
  EXPECT_EQ(ta.front()[2], "KI");
  EXPECT_EQ(column(ta, 1, "KP"), "20");
  EXPECT_EQ(column(ta, 2, "KI"), "40");
  EXPECT_EQ(column(ta, 8, "KP"), "80");
  // Vector values by component, each row's values from its own run.
  EXPECT_NE(column(ta, 1, "poles[0]"), "(no column poles[0])");
  EXPECT_NE(column(ta, 1, "routh_margin"), column(ta, 3, "routh_margin"));
  const auto s = nlohmann::json::parse(std::ifstream(two + "/sweep.json"));
  EXPECT_EQ(s["scenario"], "mass_pulley_pid");
  EXPECT_EQ(s["runs"], 8);
  EXPECT_EQ(s["jobs"], 2);
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["grid"][0]["values"], nlohmann::json::array({20.0, 40.0, 60.0, 80.0}));
  EXPECT_TRUE(s["machine"].contains("cores"));
}

TEST(Sweep, MonteCarloDrawsAreTheSameForAnyNumberOfThreads) {
  const std::string one = test::freshDir(test::testName() + "_1"), two = test::freshDir(test::testName() + "_2");
  const auto a = sweepRun("mass_pulley_pid --random 'M=uniform(0.5,2)' --random 'q0[0]=normal(0,0.05)' --random 'q0[1]=normal(0,0.05)' "
                          "--samples 6 --seed 3 --duration 2 --quiet --jobs 1 --out " + one);
  const auto b = sweepRun("mass_pulley_pid --random 'M=uniform(0.5,2)' --random 'q0[0]=normal(0,0.05)' --random 'q0[1]=normal(0,0.05)' "
                          "--samples 6 --seed 3 --duration 2 --quiet --jobs 2 --out " + two);
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const auto ta = table(one + "/sweep.csv");
  ASSERT_EQ(ta.size(), 7u);
  EXPECT_EQ(ta, table(two + "/sweep.csv"));
  EXPECT_NE(column(ta, 1, "M"), column(ta, 2, "M"));
}

TEST(Sweep, ARunThatFailsItsChecksIsARowAndTheSweepGoesOn) {
  // Computed torque with gains 4, 4 on both world axes realizes eq. (6) only where the normal gains
  // equal the tangent ones (4, 4): with kp_n = 16 its checks fail, and the next run still runs.
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("rp_task_frame_fl --controller computed_torque --controller-set kp=4 --controller-set kd=4 "
                          "--set kd_n=4 --grid kp_n=16,4 --quiet --check --out " + dir);
  EXPECT_EQ(r.code, 1) << "--check: a run's status was not ok\n" << r.output;
  const auto t = table(dir + "/sweep.csv");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(column(t, 1, "status"), "checks_failed");
  EXPECT_NE(column(t, 1, "failed_checks").find("p_half"), std::string::npos) << column(t, 1, "failed_checks");
  EXPECT_EQ(column(t, 2, "status"), "ok");
  EXPECT_EQ(column(t, 2, "failed_checks"), "");
}

struct BadSweep {
  const char* label;
  const char* args;
  const char* message;
};
std::ostream& operator<<(std::ostream& os, const BadSweep& b) { return os << b.label; }
class SweepRefusal : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepRefusal, IsExitTwoBeforeAnyRunAndWritesNothing) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun(std::string(GetParam().args) + " --quiet --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "nothing is written";
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, SweepRefusal,
    ::testing::Values(BadSweep{"unknown_scenario", "no_such --grid KP=1,2", "unknown scenario"},
                      BadSweep{"nothing_swept", "mass_pulley_pid", "nothing to sweep"},
                      BadSweep{"unknown_key", "mass_pulley_pid --grid KX=1,2", "unknown parameter 'KX'"},
                      BadSweep{"bad_range", "mass_pulley_pid --grid KP=1:2", "a range is a:b:n"},
                      BadSweep{"out_of_range_value", "mass_pulley_pid --grid KD=-1,5", "KD"},
                      BadSweep{"bad_distribution", "mass_pulley_pid --random 'M=gauss(1,2)' --samples 3", "is not uniform(a,b)"},
                      BadSweep{"random_without_samples", "mass_pulley_pid --random 'M=uniform(1,2)'", "needs --samples"},
                      BadSweep{"vector_without_component", "mass_pulley_pid --grid q0=0,1", "sweep one component"},
                      BadSweep{"too_many_runs", "mass_pulley_pid --grid KP=1:2:1001 --grid KI=1:2:1000", "1.001e+06 runs, above the 1000000 of --max-runs"},
                      BadSweep{"bad_duration", "mass_pulley_pid --grid KP=1,2 --duration 0.0105 --dt 0.01", "whole multiple of --dt"},
                      BadSweep{"metric_form", "mass_pulley_pid --grid KP=1,2 --metric 'os=overshoot'", "expected NAME=FUNC(COLUMN)"},
                      BadSweep{"metric_function", "mass_pulley_pid --grid KP=1,2 --metric 'os=peak(theta)'", "unknown function 'peak'"},
                      BadSweep{"metric_column", "mass_pulley_pid --grid KP=1,2 --metric 'os=overshoot(thetta)'", "has no column 'thetta'"},
                      BadSweep{"metric_band", "mass_pulley_pid --grid KP=1,2 --metric 'ts=settling_time(theta,2)'", "a fraction in (0, 1)"},
                      BadSweep{"metric_named_as_swept", "mass_pulley_pid --grid KP=1,2 --metric 'KP=max(theta)'", "KP is a swept column"},
                      BadSweep{"answers_outside_out", "planar2r_circle --grid R=0.1,0.15 --answers ../variants.md", "a file name, written into the output folder"},
                      // Lenient input refused (issue 36, items 14 and 15).
                      BadSweep{"component_of_a_number", "mass_pulley_pid --grid KP[0]=1,2", "'KP' is a number, not a vector: sweep KP, not KP[0]"},
                      BadSweep{"component_out_of_range", "mass_pulley_pid --grid q0[99999999999]=1,2", "is out of range"},
                      BadSweep{"seed_empty", "mass_pulley_pid --random 'M=uniform(1,2)' --samples 2 --seed ''",
                               "--seed: '' is not a whole number from 0 to 18446744073709551615"},
                      BadSweep{"seed_above_2_64", "mass_pulley_pid --random 'M=uniform(1,2)' --samples 2 --seed 18446744073709551616",
                               "--seed: '18446744073709551616' is not a whole number"},
                      BadSweep{"swept_twice", "mass_pulley_pid --grid KP=20,40 --grid KP=1,2", "KP is swept twice"},
                      BadSweep{"answers_as_lock", "planar2r_circle --grid R=0.1,0.15 --answers .robosim.lock",
                               "a name robosim keeps for itself"},
                      BadSweep{"answer_without_sheet", "planar2r_circle --grid R=0.1,0.15 --answer q0_up", "--answer needs --answers"},
                      BadSweep{"boundary_level", "mass_pulley_pid --grid KP=1,2 --grid KI=1,2 --boundary routh_margin=x", ""},
                      // The settings every run shares, refused once before any run (issue 36, item 9).
                      BadSweep{"shared_unknown_controller", "mass_pulley_pid --grid KP=50,60 --controller nope",
                               "the settings every run shares: "},
                      BadSweep{"shared_missing_model", "mass_pulley_pid --grid KP=50,60 --set model=/nonexistent.xml",
                               "/nonexistent.xml"},
                      BadSweep{"shared_controller_key", "rp_task_frame_fl --grid kp_t=4,16 --controller computed_torque "
                               "--controller-set zz=1", "zz"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(Sweep, AnEarlierTableIsNeverReplacedUnasked) {
  const std::string dir = test::freshDir(test::testName());
  ASSERT_EQ(sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --quiet --out " + dir).code, 0);
  const std::string before = test::runCommand("cat '" + dir + "/sweep.csv'").output;
  const auto again = sweepRun("mass_pulley_pid --grid KP=30,50 --duration 1 --quiet --out " + dir);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("--resume continues it, --fresh replaces it"), std::string::npos) << again.output;
  EXPECT_EQ(test::runCommand("cat '" + dir + "/sweep.csv'").output, before);
  // Another sweep's table is not resumed either.
  const auto other = sweepRun("mass_pulley_pid --grid KI=30,50 --duration 1 --quiet --resume --out " + dir);
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("was made by another sweep: its grid"), std::string::npos) << other.output;
  // Nor one of other settings: its draws or its runs would not be this sweep's.
  const auto seed = sweepRun("mass_pulley_pid --grid KP=20,40 --duration 2 --quiet --resume --out " + dir);
  EXPECT_EQ(seed.code, 2) << seed.output;
  EXPECT_NE(seed.output.find("its settings"), std::string::npos) << seed.output;
  // A table without its sweep.json, or with one that is not a record, proves nothing: refused, even
  // with the table's own grid (issue 36, item 5).
  const std::string record = test::runCommand("cat '" + dir + "/sweep.json'").output;
  fs::remove(dir + "/sweep.json");
  for (const std::string& grid : {"KI=30,50", "KP=20,40"}) {
    const auto missing = sweepRun("mass_pulley_pid --grid " + grid + " --duration 1 --quiet --resume --out " + dir);
    EXPECT_EQ(missing.code, 2) << missing.output;
    EXPECT_NE(missing.output.find("sweep.json (the record of the sweep that wrote"), std::string::npos) << missing.output;
  }
  for (const char* garbage : {"not json", "[1,2]"}) {
    std::ofstream(dir + "/sweep.json") << garbage;
    const auto damaged = sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --quiet --resume --out " + dir);
    EXPECT_EQ(damaged.code, 2) << damaged.output;
    EXPECT_NE(damaged.output.find("is not a sweep's record"), std::string::npos) << damaged.output;
  }
  // Rows edited by hand: each refused, naming its line.
  std::ofstream(dir + "/sweep.json") << record;
  const std::string csv = test::runCommand("cat '" + dir + "/sweep.csv'").output;
  const size_t row1 = csv.find('\n') + 1;  // the first row: "0,20,..."
  const struct {
    std::string from, to, message;
    int line;
  } edits[] = {{"0,20,", "9999,20,", "its index '9999' is not one of this sweep's runs 0..1", 2},
               {"0,20,", "-5,20,", "its index '-5' is not one of this sweep's runs", 2},
               {"0,20,", "0,999,", "run 0 has KP = 999, this sweep's run 0 has KP = 20", 2},
               {"0,20,", "1,40,", "run 1 appears twice", 3},
               {"0,20,", std::string("0,2\0", 4) + "0,", "it holds a NUL byte", 2}};
  for (const auto& e : edits) {
    std::string edited = csv;
    edited.replace(row1, e.from.size(), e.to);
    std::ofstream(dir + "/sweep.csv", std::ios::binary) << edited;
    const auto r = sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --quiet --resume --out " + dir);
    EXPECT_EQ(r.code, 2) << e.to << ": " << r.output;
    EXPECT_NE(r.output.find("sweep.csv line " + std::to_string(e.line) + " is not a row of this sweep: " + e.message), std::string::npos)
        << r.output;
  }
  std::ofstream(dir + "/sweep.csv", std::ios::binary) << csv;
  EXPECT_EQ(sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --quiet --resume --out " + dir).code, 0);
  EXPECT_EQ(sweepRun("mass_pulley_pid --grid KP=30,50 --duration 1 --quiet --fresh --out " + dir).code, 0);
  EXPECT_EQ(column(table(dir + "/sweep.csv"), 1, "KP"), "30");
}

// Links planted in --out under the sweep's names (plots, runs, sweep.json) are refused before any run,
// never followed: nothing is written outside --out (issue 36, item 6). The temporary files' names
// (sweep.csv.tmp-<pid>) are made exclusively: tests/report/atomic_file_test.cc.
TEST(Sweep, LinksPlantedUnderItsNamesAreRefusedNotFollowed) {
  const fs::path victim = test::freshDir(test::testName() + "_victim");
  fs::create_directories(victim);
  std::ofstream(victim / "file") << "not robosim's";
  for (const std::string name : {"plots", "runs", "sweep.json", "sweep.csv"}) {
    const fs::path dir = test::freshDir(test::testName() + "_" + name);
    fs::create_directories(dir);
    if (name == "plots" || name == "runs") fs::create_directory_symlink(victim, dir / name);
    else fs::create_symlink(victim / "file", dir / name);
    const auto r = sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --keep-runs --quiet --fresh --out " + dir.string());
    EXPECT_EQ(r.code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find("'" + (dir / name).string() + "' is a symbolic link"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_symlink(dir / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "sweep.csv") && !fs::is_symlink(dir / "sweep.csv")) << name << ": the sweep ran";
  }
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(victim)) ++entries;
  EXPECT_EQ(entries, 1u) << "something was written through a link into " << victim;
  EXPECT_EQ(test::runCommand("cat '" + (victim / "file").string() + "'").output, "not robosim's");
}

// A --resume after the --config file was edited is another sweep's: its rows would mix two files'
// parameters (issue 36, item 5). The file's content is part of the settings sweep.json records.
TEST(Sweep, AResumeAfterTheConfigFileChangedIsRefused) {
  const std::string dir = test::freshDir(test::testName()), config = dir + "_config.yaml";
  std::ofstream(config) << "KI: 30\n";
  const std::string args = "mass_pulley_pid --grid KP=20,40 --duration 0.5 --quiet --config " + config + " --out " + dir;
  ASSERT_EQ(sweepRun(args).code, 0);
  std::ofstream(config) << "KI: 5\n";
  const auto r = sweepRun(args + " --resume");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("was made by another sweep: its settings' config_sha256"), std::string::npos) << r.output;
  std::ofstream(config) << "KI: 30\n";
  EXPECT_EQ(sweepRun(args + " --resume").code, 0) << "the same file again continues it";
}

// Starts a sweep, waits until its sweep.csv holds `rows` rows, sends `sig`; returns the exit code.
int interruptAfter(const std::string& args, const std::string& csv, size_t rows, int sig) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec '" + sweepTool() + "' " + args + " >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  for (int i = 0; i < 600; ++i) {
    if (fs::exists(csv) && table(csv).size() > rows) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Sweep, AnInterruptedSweepKeepsWholeRowsAndResumeCompletesIt) {
  const std::string dir = test::freshDir(test::testName()), whole = test::freshDir(test::testName() + "_whole");
  const std::string args = "mass_pulley_pid --grid KP=20:80:30 --duration 2 --quiet";
  const int code = interruptAfter(args + " --jobs 1 --out " + dir, dir + "/sweep.csv", 2, SIGINT);
  ASSERT_EQ(code, 130);
  const auto part = table(dir + "/sweep.csv");
  ASSERT_GE(part.size(), 3u);
  ASSERT_LT(part.size(), 31u) << "the sweep was interrupted before its end";
  for (const auto& row : part) EXPECT_EQ(row.size(), part.front().size()) << "whole rows only";
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir + "/sweep.json"))["interrupted_by"], "SIGINT");
  const auto resumed = sweepRun(args + " --jobs 2 --resume --out " + dir);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const auto s = nlohmann::json::parse(std::ifstream(dir + "/sweep.json"));
  EXPECT_EQ(s["runs_resumed"], static_cast<long>(part.size() - 1));
  EXPECT_EQ(s["complete"], true);
  ASSERT_EQ(sweepRun(args + " --jobs 2 --out " + whole).code, 0);
  EXPECT_EQ(table(dir + "/sweep.csv"), table(whole + "/sweep.csv"));
}

// A --fresh sweep of another seed, killed as soon as its sweep.json names it, leaves none of the earlier
// sweep's rows to adopt: its resume makes every row with its own draws (issue 36, item 5).
TEST(Sweep, AFreshSweepKilledAtOnceLeavesNoEarlierRowsToAdopt) {
  const std::string dir = test::freshDir(test::testName()), whole = test::freshDir(test::testName() + "_whole");
  const std::string args = "mass_pulley_pid --random 'KP=uniform(20,80)' --samples 6 --duration 1 --quiet --jobs 1";
  ASSERT_EQ(sweepRun(args + " --seed 7 --out " + dir).code, 0);
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec '" + sweepTool() + "' " + args + " --seed 8 --fresh --out " + dir + " >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  for (int i = 0; i < 600; ++i) {
    const nlohmann::json record = nlohmann::json::parse(test::runCommand("cat '" + dir + "/sweep.json' 2>/dev/null").output, nullptr, false);
    if (record.is_object() && record.value("seed", 0) == 8) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const auto resumed = sweepRun(args + " --seed 8 --resume --out " + dir);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  ASSERT_EQ(sweepRun(args + " --seed 8 --out " + whole).code, 0);
  EXPECT_EQ(table(dir + "/sweep.csv"), table(whole + "/sweep.csv")) << "rows of the seed-7 sweep were kept";
}

// The sweep's own files under fault injection (issue 36, item 5): killed by SIGKILL at each rename
// it makes (sweep.json, sweep.csv, the plots: each written as a temporary file and renamed), the folder
// holds a table of whole rows that --resume completes to the uninterrupted table, byte for byte but
// wall_s.
TEST(Sweep, AKillAtAnyRenameLeavesATableThatResumesToTheWholeOne) {
  ASSERT_EQ(test::runCommand("strace -V > /dev/null 2>&1").code, 0) << "strace is missing (scripts/install-deps.sh installs it)";
  const std::string args = "mass_pulley_pid --grid KP=20:80:4 --duration 0.5 --quiet --jobs 1";
  const std::string whole = test::freshDir(test::testName() + "_whole"), dir = test::freshDir(test::testName());
  ASSERT_EQ(sweepRun(args + " --out " + whole).code, 0);
  const std::string renames = "rename,renameat,renameat2";
  const auto counted = test::runCommand("strace -f -qq -e trace=" + renames + " -o /dev/stdout '" + sweepTool() + "' " + args +
                                        " --out " + test::freshDir(test::testName() + "_count") + " | grep -c rename");
  const int calls = std::stoi(counted.output);
  ASSERT_GE(calls, 3) << counted.output;
  for (int n = 1; n <= calls; ++n) {
    fs::remove_all(dir);
    const auto killed = test::runCommand("strace -f -qq -o /dev/null -e trace=" + renames + " -e inject=" + renames +
                                         ":signal=KILL:when=" + std::to_string(n) + " '" + sweepTool() + "' " + args + " --out " + dir);
    if (fs::exists(dir + "/sweep.csv")) {
      const auto part = table(dir + "/sweep.csv");
      for (const auto& row : part) EXPECT_EQ(row.size(), part.front().size()) << "kill at rename #" << n << ": whole rows only";
    }
    const auto resumed = sweepRun(args + " --resume --out " + dir);
    ASSERT_EQ(resumed.code, 0) << "kill at rename #" << n << " of " << calls << " (exit " << killed.code << "): " << resumed.output;
    EXPECT_EQ(table(dir + "/sweep.csv"), table(whole + "/sweep.csv")) << "kill at rename #" << n << " of " << calls;
  }
}

TEST(Sweep, SigtermIsExit143WithTheFinishedRows) {
  const std::string dir = test::freshDir(test::testName());
  const int code = interruptAfter("mass_pulley_pid --grid KP=20:80:30 --duration 4 --quiet --jobs 1 --out " + dir,
                                  dir + "/sweep.csv", 1, SIGTERM);
  EXPECT_EQ(code, 143);
  EXPECT_GE(table(dir + "/sweep.csv").size(), 2u);
}

TEST(Sweep, ProgressIsALinePerTenthWhenNotATerminal) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("mass_pulley_pid --grid KP=20:80:10 --duration 1 --jobs 2 --out " + dir + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* tenth : {"sweep: 10 %: 1/10 runs", "sweep: 50 %: 5/10 runs", "sweep: 100 %: 10/10 runs"}) {
    EXPECT_NE(r.output.find(tenth), std::string::npos) << r.output;
  }
  EXPECT_NE(r.output.find("runs/s, ETA"), std::string::npos) << r.output;
  const auto quiet = sweepRun("mass_pulley_pid --grid KP=20,30 --duration 1 --quiet --out " + test::freshDir(test::testName() + "_q") + " 2>&1");
  EXPECT_EQ(quiet.output, "");
}

TEST(Sweep, PlotsAValueOverTwoKeysAndThePassFailMap) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("mass_pulley_pid --grid KP=40,20 --grid KI=10,40 --duration 2 --quiet --plot routh_margin "
                          "--boundary routh_margin --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* png : {"routh_margin.png", "checks.png"}) {
    const auto probe = test::runCommand("ffprobe -v error -show_entries stream=width,height -of csv=p=0 '" + dir + "/plots/" + png + "'");
    EXPECT_EQ(probe.output, "960,720\n") << png;
  }
  // A value the runs do not have: the table is kept, the plot refused.
  const std::string bad_dir = test::freshDir(test::testName() + "_bad");
  const auto bad = sweepRun("mass_pulley_pid --grid KP=40,20 --duration 1 --quiet --plot no_such_value --out " + bad_dir);
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("no number in a column 'no_such_value'"), std::string::npos) << bad.output;
  EXPECT_EQ(table(bad_dir + "/sweep.csv").size(), 3u);
}

TEST(Sweep, TheScenarioMayComeAfterTheRepeatedOptions) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("--grid KP=20,40 --grid KI=10,20 --set KD=25 mass_pulley_pid --duration 1 --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(table(dir + "/sweep.csv").size(), 5u);
}

TEST(Sweep, KeepRunsWritesEachRunsSummaryAndLog) {
  const std::string dir = test::freshDir(test::testName());
  ASSERT_EQ(sweepRun("mass_pulley_pid --grid KP=20,40 --duration 1 --quiet --keep-runs --out " + dir).code, 0);
  const auto s = test::readSummary(dir + "/runs/1");
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["params"]["KP"], 40.0);
  EXPECT_TRUE(fs::exists(dir + "/runs/1/log.csv"));
}

// The log's figures (--metric) of rp_task_frame_fl's tangential error, e'' + kd e' + kp e = 0 from
// e(0) = e0, e'(0) = 0 (the path starts at rest, so does the robot): its overshoot past zero is the
// textbook exp(-pi zeta / sqrt(1 - zeta^2)) below critical damping and none above, and its 2 %
// settling time that of the closed-form column the scenario logs beside it.
TEST(Sweep, LogMetricsMeetTheSecondOrderClosedForm) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("rp_task_frame_fl --grid kp_t=4,16 --grid kd_t=1,2,8 --duration 25 --metric 'os=overshoot(err_t)' "
                          "--metric 'ts=settling_time(err_t,0.02)' --metric 'ts_cf=settling_time(e_t_cf)' "
                          "--metric 'peak=max_abs(err_t)' --metric 'last=final(err_t)' --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = table(dir + "/sweep.csv");
  ASSERT_EQ(t.size(), 7u);
  for (size_t row = 1; row < t.size(); ++row) {
    const double kp = std::stod(column(t, row, "kp_t")), kd = std::stod(column(t, row, "kd_t"));
    const double zeta = kd / (2 * std::sqrt(kp));
    EXPECT_NEAR(std::stod(column(t, row, "zeta[0]")), zeta, 1e-15);
    const double os_cf = zeta < 1 ? std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)) : 0.0;
    // The peak falls between two 1 ms rows (flat there: ~1e-7), and overshoot is measured from the
    // final value, within 4e-6 of zero after 25 s at the slowest of these gains.
    EXPECT_NEAR(std::stod(column(t, row, "os")), os_cf, 2e-5) << "kp " << kp << " kd " << kd;
    EXPECT_NEAR(std::stod(column(t, row, "ts")), std::stod(column(t, row, "ts_cf")), 1.5e-3) << "kp " << kp << " kd " << kd;
    // e0 = R^T (Pi - p(q0)) along the path's tangent: (-0.8, -0.6) . ((2, 3) - (2, 0)) = -1.8 m.
    EXPECT_NEAR(std::stod(column(t, row, "peak")), 1.8, 1e-9);
    EXPECT_LT(std::abs(std::stod(column(t, row, "last"))), 1e-3);
  }
}

// --answers: a sheet of the runs that passed, each answer its run's value, the failed one left out
// with its reason. The second circle (centre (0.56, 0.7), radius 0.09) reaches 0.98 m of the 1 m
// reach: from the offset start the task error departs from its closed form, and its checks fail.
TEST(Sweep, TheVariantSheetKeepsVerifiedRunsAndSaysWhichItLeftOut) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("planar2r_circle --grid 'C0[0]=0.2,0.56' --grid 'C0[1]=0.3,0.7' --set R=0.09 --set v=2.75 "
                          "--set q0=0,0.37 --answers variants.md --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = table(dir + "/sweep.csv");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(column(t, 4, "status"), "checks_failed") << "the circle near the reach";
  std::ifstream in(dir + "/variants.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string sheet = text.str();
  EXPECT_NE(sheet.find("# planar2r_circle: 3 variants with verified answers"), std::string::npos) << sheet;
  EXPECT_NE(sheet.find("| Variant | run | C0[0] [m] | C0[1] [m] |"), std::string::npos) << sheet;
  EXPECT_NE(sheet.find("q0_up [rad] | q0_down [rad] | qd0_up [rad/s] | qd0_down [rad/s] | e0 [m] | qd0 [rad/s] |"),
            std::string::npos) << sheet;
  EXPECT_NE(sheet.find("- run 3: checks_failed (failed: "), std::string::npos) << sheet;
  // Each kept row's answers are its run's values, to 4 decimals.
  for (size_t row = 1; row <= 3; ++row) {
    char cell[64];
    std::snprintf(cell, sizeof(cell), "(%.4f, %.4f)", std::stod(column(t, row, "q0_up[0]")), std::stod(column(t, row, "q0_up[1]")));
    EXPECT_NE(sheet.find(cell), std::string::npos) << cell << "\n" << sheet;
  }
  EXPECT_NE(sheet.find("Common to every variant: q0 = (0, 0.37); qd0 = (0, 0); L1 = 0.5 m;"), std::string::npos) << sheet;
  // A value the runs do not have: exit 2, the table kept.
  const std::string again = test::freshDir(test::testName() + "_unknown");
  const auto bad = sweepRun("planar2r_circle --grid R=0.1,0.15 --answers v.md --answer q0_sideways --quiet --out " + again);
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("the runs have no value 'q0_sideways' (they have: "), std::string::npos) << bad.output;
  EXPECT_TRUE(fs::exists(again + "/sweep.csv"));
  EXPECT_FALSE(fs::exists(again + "/v.md"));
}

// --decimals rounds each draw, so that a sheet prints exactly what ran.
TEST(Sweep, DecimalsRoundTheDraws) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = sweepRun("mass_pulley_pid --random 'M=uniform(0.5,2)' --samples 5 --seed 9 --decimals 2 --duration 1 --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = table(dir + "/sweep.csv");
  ASSERT_EQ(t.size(), 6u);
  for (size_t row = 1; row < t.size(); ++row) {
    const double m = std::stod(column(t, row, "M"));
    EXPECT_NEAR(m * 100, std::round(m * 100), 1e-9) << column(t, row, "M");
  }
}

}  // namespace
}  // namespace robosim::sweep_tool_test
