// The output transaction (app/output_transaction.h) proven as SQLite proves its journal: a rerun
// over a whole earlier run is crashed (the process ends) or failed (ENOSPC, EIO) at each system
// call that changes the folder, one at a time, in-process; and a real scenario binary is killed
// with SIGKILL, or given ENOSPC, at each of its writes, renames, removals and syncs (strace's
// fault injection). After each, the folder is exactly the earlier run or exactly the new one (plus
// the user's own files), and whenever a summary.json is there, every file it lists is its run's.
// Then the folder's own names: links planted there are refused, never followed, and a refused run
// removes only folders it made.
#include "app/output_transaction.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <set>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scenarios/params.h"
#include "tests/support/run_binary.h"

namespace robosim::output_transaction_test {
namespace {

namespace fs = std::filesystem;
using app::OutputTransaction;
using Files = std::map<std::string, std::string>;  // relative path -> content ("-> target" for a link)

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Everything in the folder but the lock file (its pid changes), links as links.
Files snapshot(const fs::path& dir) {
  Files files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), dir).string();
    if (rel == ".robosim.lock") continue;
    if (it->is_symlink()) files[rel] = "-> " + fs::read_symlink(it->path()).string();
    else if (it->is_directory()) files[rel + "/"] = "";
    else if (!it->is_regular_file()) files[rel] = "(special file)";  // a FIFO: reading it would block
    else files[rel] = slurp(it->path());
  }
  return files;
}

void plant(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A run as the binary writes one: its outputs staged, summary.json listing them, committed.
// Returns the commit's errors (or the exception's text).
std::string writeRun(const fs::path& dir, const std::string& tag, const std::vector<std::string>& plots, bool picture) {
  try {
    OutputTransaction out(dir, false);
    std::vector<std::string> files = {"summary.json", "log.csv"};
    plant(out.stage() / "log.csv", "t,q\n0," + tag + "\n");
    if (picture) {
      plant(out.stage() / "final.png", "picture of " + tag);
      files.push_back("final.png");
    }
    for (const std::string& p : plots) {
      plant(out.stage() / "plots" / p, "plot " + p + " of " + tag);
      files.push_back("plots/" + p);
    }
    files.push_back("report.html");
    if (!out.blockedTargets(files).empty()) return "blocked";
    out.writeStaged("summary.json", nlohmann::json({{"run", tag}, {"outputs", files}}).dump());
    out.writeStaged("report.html", "<html>" + tag + "</html>");
    return out.commit(files);
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Opening the folder finishes or discards what a crashed run left; then nothing is staged.
void recoverFolder(const fs::path& dir) {
  OutputTransaction out(dir, false);
  out.abort();
}

// The reader's guarantee at any instant: a summary.json there and the files it lists are one run's.
void expectSummaryConsistent(const fs::path& dir, const Files& a, const Files& b, const std::string& when) {
  if (!fs::exists(dir / "summary.json")) return;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"), nullptr, false);
  ASSERT_TRUE(s.is_object()) << when << ": a summary.json that does not parse";
  const Files& run = s["run"] == "A" ? a : b;
  for (const auto& f : s["outputs"]) {
    const std::string name = f.get<std::string>();
    ASSERT_TRUE(fs::exists(dir / name)) << when << ": summary.json of run " << s["run"] << " lists " << name << ", absent";
    EXPECT_EQ(slurp(dir / name), run.at(name)) << when << ": " << name << " is not run " << s["run"] << "'s";
  }
}

struct Scene {
  fs::path dir, pristine;
  Files a, b;  // the folder holding the earlier run A, and holding the new run B instead
};

// Run A (plots p1, p2 and a picture) and the user's own files; B replaces p1 by p3, keeps p2, has
// no picture. `b` comes from committing B without faults on a copy.
Scene makeScene(const std::string& name) {
  Scene s;
  s.dir = test::freshDir(name);
  s.pristine = test::freshDir(name + "_pristine");
  EXPECT_EQ(writeRun(s.pristine, "A", {"p1.png", "p2.png"}, true), "");
  plant(s.pristine / "notes.txt", "the user's notes");
  plant(s.pristine / "plots" / "mine.png", "the user's own plot");
  plant(s.pristine / ".staging-backup" / "thesis.tex", "the user's thesis");
  s.a = snapshot(s.pristine);
  fs::copy(s.pristine, s.dir, fs::copy_options::recursive);
  EXPECT_EQ(writeRun(s.dir, "B", {"p2.png", "p3.png"}, false), "");
  s.b = snapshot(s.dir);
  EXPECT_NE(s.a, s.b);
  return s;
}

void reset(const Scene& s) {
  fs::remove_all(s.dir);
  fs::copy(s.pristine, s.dir, fs::copy_options::recursive);
}

// The fault hook of the forked child: the k-th call crashes it or fails.
int g_countdown = 0;
bool g_crash = false;
int faultAtK(const char* op) {
  if (--g_countdown != 0) return 0;
  if (g_crash) ::_exit(86);  // no destructors, no cleanup: as a kill
  return std::strcmp(op, "write") == 0 || std::strcmp(op, "create") == 0 ? ENOSPC : EIO;
}

// Runs B in a child with a fault at its k-th call; the child's exit: 86 crashed, 0 B committed
// without meeting the fault, 1 B reported an error, 2 committed after an ignored fault.
int runBWithFaultAt(const Scene& s, int k, bool crash) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    g_countdown = k;
    g_crash = crash;
    app::setFaultHookForTests(faultAtK);
    const std::string error = writeRun(s.dir, "B", {"p2.png", "p3.png"}, false);
    ::_exit(!error.empty() ? 1 : g_countdown > 0 ? 0 : 2);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void faultAtEveryStep(bool crash) {
  const Scene s = makeScene(crash ? "crash_each_step" : "fail_each_step");
  int k = 1, exit = 0;
  for (; k < 500; ++k) {
    reset(s);
    exit = runBWithFaultAt(s, k, crash);
    const std::string when = std::string(crash ? "crash" : "failure") + " at call " + std::to_string(k);
    ASSERT_NE(exit, -1) << when;
    expectSummaryConsistent(s.dir, s.a, s.b, when + ", before recovery");
    recoverFolder(s.dir);
    const Files now = snapshot(s.dir);
    EXPECT_TRUE(now == s.a || now == s.b) << when << ": the folder is neither the earlier run nor the new one";
    if (exit == 0) break;  // B ran to its end without reaching call k: every call has had its turn
  }
  EXPECT_EQ(exit, 0);
  EXPECT_GT(k, 30) << "the transaction makes this many calls that change the folder";
}

TEST(OutputTransaction, ACrashAtAnyStepLeavesTheEarlierRunOrTheNewOne) { faultAtEveryStep(true); }

TEST(OutputTransaction, AFailureAtAnyStepLeavesTheEarlierRunOrTheNewOne) { faultAtEveryStep(false); }

// --- A real run, killed or given ENOSPC by strace at each of its calls of a kind ---------------

const std::string kEarlierArgs = "--quiet --render png --width 64 --height 48 --duration 0.3";
const std::string kNewArgs = "--quiet --render none --duration 0.3 --set alpha=3";  // the default is 2

// summary.json without what changes between runs of the same arguments (the wall times).
Files comparable(Files f) {
  if (f.count("summary.json")) {
    nlohmann::json s = nlohmann::json::parse(f["summary.json"]);
    s.erase("timing");
    s.erase("wall_s");
    f["summary.json"] = s.dump();
  }
  return f;
}

// The reader's guarantee for a real run: a summary.json there (alpha = 3: the new run, else the
// earlier one) and the files it lists are that run's.
void expectRunConsistent(const fs::path& dir, const Files& a, const Files& b, const std::string& when) {
  if (!fs::exists(dir / "summary.json")) return;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"), nullptr, false);
  ASSERT_TRUE(s.is_object()) << when << ": a summary.json that does not parse";
  const Files& run = s["params"]["alpha"] == 3 ? b : a;
  for (const auto& f : s["outputs"]) {
    const std::string name = f.get<std::string>();
    ASSERT_TRUE(fs::exists(dir / name)) << when << ": summary.json lists " << name << ", absent";
    if (name == "summary.json" || name == "report.html") continue;
    ASSERT_TRUE(run.count(name)) << when << ": summary.json lists " << name << ", which its run did not write";
    EXPECT_EQ(slurp(dir / name), run.at(name)) << when << ": " << name;
  }
}

// How many `call`s the command makes (strace -c's table: its fourth column).
int countCalls(const std::string& call, const std::string& command) {
  const std::string table = test::freshDir("strace_count_" + call) + ".txt";
  test::runCommand("strace -f -c -o " + table + " -e trace=" + call + " " + command + " > /dev/null 2>&1");
  const test::Result r = test::runCommand("awk '$NF == \"" + call + "\" {print $4}' " + table);
  return std::atoi(r.output.c_str());
}

TEST(OutputTransaction, ARealRunKilledOrOutOfSpaceAtEachCallLeavesOneWholeRun) {
  ASSERT_EQ(test::runCommand("strace -V > /dev/null 2>&1").code, 0) << "strace is missing (scripts/install-deps.sh installs it)";
  const std::string bin = test::scenarioBinary("energy_decay");
  const fs::path pristine = test::freshDir("strace_pristine"), dir = test::freshDir("strace_run"),
                 reference = test::freshDir("strace_reference");
  ASSERT_EQ(test::runCommand(bin + " " + kEarlierArgs + " --out " + pristine.string()).code, 0);
  plant(pristine / "notes.txt", "the user's notes");
  const Files a = comparable(snapshot(pristine));
  fs::copy(pristine, reference, fs::copy_options::recursive);
  const std::string rerun = bin + " " + kNewArgs + " --out ";
  ASSERT_EQ(test::runCommand(rerun + reference.string()).code, 0);
  const Files b = comparable(snapshot(reference));
  int injected = 0;
  // Every call of these kinds the run makes (the older calls too, which this run may not make).
  for (const std::string call : {"write", "writev", "fsync", "rename", "renameat", "renameat2", "unlink", "unlinkat", "mkdir",
                                 "mkdirat"}) {
    fs::remove_all(dir);
    fs::copy(pristine, dir, fs::copy_options::recursive);
    const int calls = countCalls(call, rerun + dir.string());
    for (const std::string fault : {"signal=KILL", "error=ENOSPC"}) {
      if (fault == "error=ENOSPC" && call.rfind("write", 0) != 0) continue;
      for (int n = 1; n <= calls; ++n, ++injected) {
        fs::remove_all(dir);
        fs::copy(pristine, dir, fs::copy_options::recursive);
        const std::string when = fault + " at " + call + " #" + std::to_string(n) + " of " + std::to_string(calls);
        const test::Result r = test::runCommand("strace -f -qq -o /dev/null -e trace=" + call + " -e inject=" + call + ":" +
                                                fault + ":when=" + std::to_string(n) + " " + rerun + dir.string());
        expectRunConsistent(dir, a, b, when);
        recoverFolder(dir);
        const Files now = comparable(snapshot(dir));
        EXPECT_TRUE(now == a || now == b) << when << " (exit " << r.code << "): neither the earlier run nor the new one\n"
                                          << r.output;
        if (r.code == 4) {
          EXPECT_TRUE(now == a) << when << ": an output failure replaced the earlier run\n" << r.output;
          // Every output names the system's reason (plot_data.json did not: issue 36, item 14).
          if (fault == "error=ENOSPC") EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << when << "\n" << r.output;
        } else if (r.code == 0) {
          EXPECT_TRUE(now == b) << when << ": exit 0 without the new run\n" << r.output;
        }
      }
    }
  }
  EXPECT_GT(injected, 30) << "faults injected";
}

// A run that writes no plots over one that did: the earlier run's plots/plot_data.json goes with its
// pictures (the new summary does not list it), as every file of the earlier run the new one does not
// write (issue 36, item 7).
TEST(OutputTransaction, ARerunWithoutPlotsRemovesTheEarlierRunsPlotData) {
  const std::string bin = test::scenarioBinary("energy_decay");
  const fs::path dir = test::freshDir("rerun_without_plots");
  ASSERT_EQ(test::runCommand(bin + " " + kEarlierArgs + " --out " + dir.string()).code, 0);
  ASSERT_TRUE(fs::exists(dir / "plots" / "plot_data.json")) << "the earlier run writes its plot data";
  ASSERT_EQ(test::runCommand(bin + " " + kNewArgs + " --out " + dir.string()).code, 0);
  const nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"));
  std::set<std::string> listed;
  for (const auto& f : s["outputs"]) listed.insert(f.get<std::string>());
  for (const auto& [name, text] : snapshot(dir)) {
    if (name.back() == '/') continue;  // a folder (plots/, empty now) is no file of a run
    EXPECT_TRUE(listed.count(name)) << name << " is in the folder, and the run's summary.json does not list it";
  }
}

// A run that writes plots over one that did, killed at each rename of its commit: the journal's
// replay installs every file the new run lists, its plot data included, so that the folder is one run
// (issue 36, item 1: the replay took plots/*.png only, and the earlier plot_data.json stayed).
TEST(OutputTransaction, AKillDuringTheCommitIsReplayedWithEveryFileTheRunLists) {
  ASSERT_EQ(test::runCommand("strace -V > /dev/null 2>&1").code, 0) << "strace is missing (scripts/install-deps.sh installs it)";
  const std::string bin = test::scenarioBinary("energy_decay");
  const std::string plots = "--quiet --render png --width 32 --height 24 --duration 0.05";
  const fs::path pristine = test::freshDir("replay_pristine"), dir = test::freshDir("replay_run"),
                 reference = test::freshDir("replay_reference");
  ASSERT_EQ(test::runCommand(bin + " " + plots + " --out " + pristine.string()).code, 0);
  fs::copy(pristine, reference, fs::copy_options::recursive);
  const std::string rerun = bin + " " + plots + " --set alpha=3 --out ";
  ASSERT_EQ(test::runCommand(rerun + reference.string()).code, 0);
  // report.html shows the run's wall times, which differ between two runs of the same arguments.
  const auto without_page = [](Files f) {
    f.erase("report.html");
    return f;
  };
  const Files a = without_page(comparable(snapshot(pristine))), b = without_page(comparable(snapshot(reference)));
  ASSERT_NE(a.at("plots/plot_data.json"), b.at("plots/plot_data.json")) << "the two runs' plot data differ";
  const std::string calls = "rename,renameat,renameat2";
  fs::remove_all(dir);
  fs::copy(pristine, dir, fs::copy_options::recursive);
  int renames = 0;
  for (const std::string call : {"rename", "renameat", "renameat2"}) renames += countCalls(call, rerun + dir.string());
  ASSERT_GT(renames, 3) << "the commit renames the journal and each file into place";
  int replayed = 0;
  for (int n = 1; n <= renames; ++n) {
    fs::remove_all(dir);
    fs::copy(pristine, dir, fs::copy_options::recursive);
    const std::string when = "SIGKILL at rename #" + std::to_string(n);
    const test::Result r = test::runCommand("strace -f -qq -o /dev/null -e trace=" + calls + " -e inject=" + calls +
                                            ":signal=KILL:when=" + std::to_string(n) + " " + rerun + dir.string());
    recoverFolder(dir);
    EXPECT_TRUE(fs::exists(dir / "report.html")) << when;
    const Files now = without_page(comparable(snapshot(dir)));
    std::string differs;
    for (const auto& [name, text] : now) {
      if (!b.count(name) || b.at(name) != text) differs += " " + name + (a.count(name) && a.at(name) == text ? "(=a)" : "");
    }
    for (const auto& [name, text] : b) {
      if (!now.count(name)) differs += " missing:" + name;
    }
    EXPECT_TRUE(now == a || now == b) << when << " (exit " << r.code << "): neither the earlier run nor the new one; "
                                      << "differs from the new one in" << differs;
    if (now == b && r.code != 0) ++replayed;
  }
  EXPECT_GT(replayed, 0) << "some kill fell after the commit point, so the journal was replayed";
}

// --- The folder's own names ----------------------------------------------------------------------

void expectRefusedAndUntouched(const std::string& planted_name) {
  const fs::path dir = test::freshDir("planted_" + planted_name), victim = fs::path(test::freshDir("victim_" + planted_name)) / "file";
  plant(victim, "not robosim's");
  fs::create_directories(dir);
  fs::create_symlink(victim, dir / planted_name);
  try {
    OutputTransaction out(dir, false);
    ADD_FAILURE() << planted_name << " as a link was accepted";
  } catch (const scenarios::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(planted_name), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(victim), "not robosim's") << "written through the link " << planted_name;
  EXPECT_TRUE(fs::is_symlink(dir / planted_name)) << "the user's link was removed";
}

TEST(OutputTransaction, LinksPlantedUnderItsNamesAreRefusedNotFollowed) {
  for (const char* name : {".robosim.lock", ".robosim-stage", ".robosim-commit", ".robosim-commit.tmp"}) {
    expectRefusedAndUntouched(name);
  }
}

// The refusal of an open: a ParamError naming `name`, the folder as it was.
void expectOpenRefused(const fs::path& dir, const std::string& name, const std::string& why) {
  const Files before = snapshot(dir);
  try {
    OutputTransaction out(dir, false);
    ADD_FAILURE() << dir << ": opened over " << name;
  } catch (const scenarios::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/" + name + "' " + why), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(dir), before) << "a refused open changed the folder";
}

// Links under output names: in a folder with no run they are the user's, refused and kept; over an
// earlier run that lists the name, the link is replaced as a link. Neither is ever followed.
TEST(OutputTransaction, LinksPlantedUnderOutputNamesAreNeverFollowed) {
  const fs::path victim = fs::path(test::freshDir("planted_outputs_victim")) / "file";
  plant(victim, "not robosim's");
  for (const char* name : {"summary.json", "log.csv", "report.html"}) {
    const fs::path dir = test::freshDir(std::string("planted_output_") + name);
    fs::create_directories(dir);
    fs::create_symlink(victim, dir / name);
    expectOpenRefused(dir, name, std::string(name) == "summary.json" ? "is a symbolic link" : "is not a robosim run's output");
    EXPECT_TRUE(fs::is_symlink(dir / name));
  }
  const fs::path dir = test::freshDir("planted_over_a_run");
  ASSERT_EQ(writeRun(dir, "A", {}, false), "");
  fs::remove(dir / "log.csv");
  fs::create_symlink(victim, dir / "log.csv");
  ASSERT_EQ(writeRun(dir, "B", {}, false), "");
  EXPECT_EQ(slurp(victim), "not robosim's");
  EXPECT_FALSE(fs::is_symlink(dir / "log.csv"));
  EXPECT_EQ(slurp(dir / "log.csv"), "t,q\n0,B\n");
}

// A FIFO, a socket or a device under an output's name is never opened (a FIFO would block the run,
// and its lock, in open()): refused, in a fresh folder and over an earlier run, and left in place.
TEST(OutputTransaction, ASpecialFileUnderAnOutputNameIsRefusedUnopened) {
  for (const std::string name : {"summary.json", "log.csv", "plots/plot_data.json"}) {
    for (const bool over_a_run : {false, true}) {
      const fs::path dir = test::freshDir("special_" + std::to_string(over_a_run) + fs::path(name).filename().string());
      fs::create_directories(dir / "plots");
      if (over_a_run) {
        ASSERT_EQ(writeRun(dir, "A", {"p1.png"}, false), "");
        fs::remove(dir / name);
      }
      ASSERT_EQ(::mkfifo((dir / name).c_str(), 0644), 0);
      expectOpenRefused(dir, name, "is a special file (a FIFO)");
      EXPECT_EQ(fs::status(dir / name).type(), fs::file_type::fifo);
    }
  }
  // plots itself as a FIFO: refused too, before the run.
  const fs::path plots = test::freshDir("special_plots");
  fs::create_directories(plots);
  ASSERT_EQ(::mkfifo((plots / "plots").c_str(), 0644), 0);
  expectOpenRefused(plots, "plots", "is a special file, where robosim keeps its plots");
}

// Files of robosim's names that no run of robosim's wrote are never deleted: a folder holding them
// is refused, naming one. So is a summary.json that is not a run's, and a file that the earlier
// run's summary.json does not list.
TEST(OutputTransaction, AUsersFilesUnderOutputNamesAreRefusedNotDeleted) {
  const fs::path mine = test::freshDir("users_outputs");
  for (const char* name : {"final.png", "rollout.mp4", "report.html", "log.csv"}) plant(mine / name, std::string("mine: ") + name);
  expectOpenRefused(mine, "log.csv", "is not a robosim run's output (the folder holds no robosim run");
  const fs::path summary = test::freshDir("users_summary");
  plant(summary / "summary.json", "{\"my\": \"results\"}");
  expectOpenRefused(summary, "summary.json", "is not a robosim run's summary");
  const fs::path unlisted = test::freshDir("unlisted_output");
  ASSERT_EQ(writeRun(unlisted, "A", {}, false), "");  // no picture: final.png is not A's
  plant(unlisted / "final.png", "the user's picture");
  expectOpenRefused(unlisted, "final.png", "is not one of the earlier run's outputs");
  // Moved away, the earlier run is replaced as before.
  fs::remove(unlisted / "final.png");
  EXPECT_EQ(writeRun(unlisted, "B", {}, true), "");
  EXPECT_EQ(slurp(unlisted / "final.png"), "picture of B");
}

TEST(OutputTransaction, PlotsAsALinkIsAnOutputFailureNotAWriteElsewhere) {
  const fs::path dir = test::freshDir("plots_link"), elsewhere = test::freshDir("plots_link_elsewhere");
  fs::create_directories(dir);
  fs::create_directories(elsewhere);
  fs::create_directory_symlink(elsewhere, dir / "plots");
  OutputTransaction out(dir, false);
  plant(out.stage() / "plots" / "x.png", "plot");
  std::vector<std::string> files = {"summary.json", "plots/x.png"};
  const std::vector<std::string> blocked = out.blockedTargets(files);
  ASSERT_EQ(blocked.size(), 1u);
  EXPECT_NE(blocked[0].find("plots is not a folder"), std::string::npos) << blocked[0];
  EXPECT_EQ(files, std::vector<std::string>{"summary.json"});
  out.writeStaged("summary.json", "{}");
  EXPECT_EQ(out.commit(files), "");
  EXPECT_TRUE(fs::is_empty(elsewhere)) << "a plot went through the link";
}

TEST(OutputTransaction, AUsersStagingFolderAndDanglingLinkStay) {
  const fs::path base = test::freshDir("users_entries");
  plant(base / "out" / ".staging-backup" / "thesis.tex", "the user's thesis");
  plant(base / "out" / ".staging-123" / "draft.txt", "an older robosim's name, the user's now");
  ASSERT_EQ(writeRun(base / "out", "A", {}, false), "");
  ASSERT_EQ(writeRun(base / "out", "B", {}, false), "");
  EXPECT_EQ(slurp(base / "out" / ".staging-backup" / "thesis.tex"), "the user's thesis");
  EXPECT_TRUE(fs::exists(base / "out" / ".staging-123" / "draft.txt"));
  // A dangling link as the folder, or above it: refused, the link kept.
  fs::create_symlink(base / "nowhere", base / "dangle");
  for (const fs::path& out : {base / "dangle", base / "dangle" / "sub"}) {
    EXPECT_THROW(OutputTransaction(out, false), scenarios::ParamError) << out;
    EXPECT_TRUE(fs::is_symlink(base / "dangle")) << "the user's link was removed by " << out;
  }
}

TEST(OutputTransaction, ARefusedRunRemovesTheFoldersItMadeAsGiven) {
  const fs::path base = test::freshDir("made_folders");
  fs::create_directories(base);
  // a/n1/../n2 makes a, a/n1 and a/n2; a planted lock link refuses the run after them.
  const fs::path given = base / "a" / "n1" / ".." / "n2";
  fs::create_directories(base / "victim");
  {
    OutputTransaction probe(given, false);  // makes them, then
  }  // its abort removes them again
  EXPECT_FALSE(fs::exists(base / "a")) << "folders left by a run that wrote nothing";
  fs::create_directories(base / "a" / "n2");
  fs::create_symlink(base / "victim" / "lock", base / "a" / "n2" / ".robosim.lock");
  EXPECT_THROW(OutputTransaction(given, false), scenarios::ParamError);
  EXPECT_FALSE(fs::exists(base / "a" / "n1")) << "the refused run left the folder n1 it made";
  EXPECT_TRUE(fs::is_symlink(base / "a" / "n2" / ".robosim.lock"));
  EXPECT_FALSE(fs::exists(base / "victim" / "lock"));
}

}  // namespace
}  // namespace robosim::output_transaction_test
