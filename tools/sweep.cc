// sweep: many runs of one scenario in one process (docs/user/sweeps.md).
//   build/tools/sweep NAME --grid KEY=a:b:n [--grid KEY=v1,v2] [--random KEY=uniform(a,b) --samples N --seed S]
//                     [--set ... --duration ... --controller ...] [--jobs N] [--out DIR] [--resume]
// writes DIR/sweep.csv (one row per run) and DIR/sweep.json (what was swept, the totals, the machine).
#include <fcntl.h>
#include <sys/stat.h>
#include <malloc.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <charconv>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/output_lock.h"
#include "app/run_pipeline.h"
#include "app/run_request.h"
#include "app/run_status.h"
#include "app/run_watchdog.h"
#include "app/time_options.h"
#include "controllers/plugin_loader.h"
#include "core/bounded_file.h"
#include "report/atomic_file.h"
#include "report/seed_answers.h"
#include "scenarios/catalog.h"
#include "scenarios/config_file.h"
#include "sweep/answer_sheet.h"
#include "sweep/heap_settings.h"
#include "sweep/mpi_pool.h"
#include "sweep/progress.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_run.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_table.h"
#include "sweep/thread_pool.h"

namespace {

namespace fs = std::filesystem;
using namespace robosim;

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onStop(int sig) { g_stop_signal = sig; }

struct Options {
  std::string scenario, out, boundary, answers_file;
  app::RunRequest request;  // what every run shares, as the scenario binary reads it
  std::vector<std::string> grid, random, plot, metrics, answers;
  int decimals = -1;
  std::string command;  // the command line, for the variant sheet
  long samples = 0, max_runs = 1000000;
  std::string seed = "0";  // --seed, parsed strictly (parseSeed): CLI11 took '' as 0 and saturated 2^64
  int jobs = 0;
  bool resume = false, fresh = false, keep_runs = false, quiet = false, check = false;
};

nlohmann::json machine() {
  char host[256] = "";
  gethostname(host, sizeof(host) - 1);
  struct utsname u {};
  uname(&u);
  return {{"hostname", host}, {"cores", std::thread::hardware_concurrency()}, {"system", std::string(u.sysname) + " " + u.release},
          {"arch", u.machine}};
}

// --seed: a whole number 0 .. 2^64 - 1, all of the text (no sign, no spaces, not empty).
uint64_t parseSeed(const std::string& text) {
  uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw scenarios::ParamError("--seed: '" + text.substr(0, 40) + "' is not a whole number from 0 to 18446744073709551615");
  }
  return seed;
}

// What is swept, validated before any run.
sweep::SweepSpec parseSpec(const Options& o) {
  sweep::SweepSpec spec;
  for (const auto& g : o.grid) spec.grid.push_back(sweep::parseGrid(g));
  for (const auto& r : o.random) spec.random.push_back(sweep::parseRandom(r));
  if (spec.grid.empty() && spec.random.empty()) throw scenarios::ParamError("nothing to sweep: give --grid or --random");
  // One axis or draw per key: a second (--grid KP=20,40 --grid KP=1,2) would overwrite the first's values.
  const std::vector<std::string> columns = sweep::sweptColumns(spec);
  for (size_t i = 0; i < columns.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (columns[i] == columns[j]) throw scenarios::ParamError(columns[i] + " is swept twice (--grid or --random): give it once");
    }
  }
  if (!spec.random.empty() && o.samples < 1) throw scenarios::ParamError("--random needs --samples N (N >= 1)");
  if (spec.random.empty() && o.samples > 0) throw scenarios::ParamError("--samples needs --random");
  spec.samples = std::max(1L, o.samples);
  spec.seed = parseSeed(o.seed);
  spec.decimals = o.decimals;
  if (!o.boundary.empty()) sweep::parseBoundary(o.boundary);
  return spec;
}

// The variant sheet's answers: (value, unit) pairs, the seed's printed ones by default.
std::vector<std::pair<std::string, std::string>> askedAnswers(const Options& o, const std::string& scenario) {
  std::vector<std::pair<std::string, std::string>> asked;
  if (o.answers_file.empty()) {
    if (!o.answers.empty()) throw scenarios::ParamError("--answer needs --answers FILE");
    return asked;
  }
  if (o.answers_file.find('/') != std::string::npos || o.answers_file == "." || o.answers_file == ".." ||
      o.answers_file == "sweep.csv" || o.answers_file == "sweep.json") {
    throw scenarios::ParamError("--answers " + o.answers_file + ": a file name, written into the output folder (--out)");
  }
  // The names robosim keeps for itself in a folder: the lock, the stage, the journal; and the folders.
  if (o.answers_file.rfind(".robosim", 0) == 0 || o.answers_file == "plots" || o.answers_file == "runs") {
    throw scenarios::ParamError("--answers " + o.answers_file + ": a name robosim keeps for itself in the output folder; " +
                                "give the sheet another name (answers.md)");
  }
  const auto known = sweep::askedValues(scenario);
  if (o.answers.empty()) {
    if (known.empty()) {
      throw scenarios::ParamError("--answers: " + scenario + " records no printed answers (scenarios/" + scenario +
                                  "/seed_answers.yaml): name the values with --answer VALUE");
    }
    return known;
  }
  for (const auto& a : o.answers) {
    const auto it = std::find_if(known.begin(), known.end(), [&](const auto& k) { return k.first == a; });
    asked.emplace_back(a, it == known.end() ? "" : it->second);
  }
  return asked;
}

// The log's figures (--metric), on columns the scenario logs (those of the first run's plan).
void addMetrics(const Options& o, const sweep::SweepSpec& spec, sweep::SweepBase& base) {
  for (const auto& m : o.metrics) {
    base.metrics.push_back(sweep::parseMetric(m));
    for (size_t k = 0; k + 1 < base.metrics.size(); ++k) {
      if (base.metrics[k].name == base.metrics.back().name) throw scenarios::ParamError("--metric " + m + ": a second metric named " + base.metrics.back().name);
    }
    for (const auto& c : sweep::sweptColumns(spec)) {
      if (c == base.metrics.back().name) throw scenarios::ParamError("--metric " + m + ": " + c + " is a swept column");
    }
  }
  if (base.metrics.empty()) return;
  scenarios::ParamSet p = *base.params;
  sweep::applyPoint(sweep::runPoint(spec, 0), p);
  scenarios::Runner runner(base.entry->make, p, base.duration_s, base.dt_s, 0, base.controller);
  runner.prepare();
  std::vector<std::string> columns = runner.run().log().columns();
  for (const auto& d : runner.plan().derived) {
    if (!d.own_law_only || runner.exerciseController()) columns.push_back(d.name);
  }
  if (const std::string missing = sweep::missingMetricColumns(base.metrics, columns); !missing.empty()) {
    throw scenarios::ParamError(missing);
  }
}

// One sweep, stage by stage: validate (every rank) -> open the output folder (rank 0) -> run the
// points (threads, or MPI ranks) -> write sweep.csv, sweep.json, the plots and the variant sheet.
class Sweep {
 public:
  Sweep(const Options& o, const sweep::MpiSession* mpi)
      : o_(o), mpi_(mpi), writer_(!mpi || mpi->rank() == 0), entry_(scenarios::findScenario(o.scenario)),
        info_(entry_.make()->info()), table_({}) {}

  int run() {
    validate();
    if (const int code = openOutput(); code >= 0) return code;
    runPoints();
    if (mpi_ && !writer_) return g_stop_signal ? app::exitCodeForSignal(g_stop_signal) : app::kExitOk;
    save();
    writeSummary(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count());
    if (!write_error_.empty()) {
      std::cerr << "sweep: error while writing outputs: " << write_error_ << "\n";
      return app::kExitOutputFailed;
    }
    if (g_stop_signal) return interrupted();
    return finishOutputs();
  }

 private:
  // Everything up to the runs, on every rank: what is swept and the shared settings. Bad input throws.
  void validate() {
    spec_ = parseSpec(o_);
    asked_ = askedAnswers(o_, info_.name);
    n_ = sweep::runCount(spec_, o_.max_runs);
    // The settings every run shares, as the scenario binary reads them (app/run_request.h).
    const std::unique_ptr<scenarios::Scenario> probe = entry_.make();
    app::ResolvedRun resolved = app::resolveRunRequest(o_.request, *probe);
    base_.entry = &entry_;
    base_.params = std::make_shared<scenarios::ParamSet>(resolved.params);
    base_.controller = resolved.controller;
    base_.duration_s = resolved.duration_s;
    base_.dt_s = resolved.dt_s;
    // Every point's values in range before any run: a bad grid is refused whole.
    for (long i = 0; i < n_; ++i) {
      scenarios::ParamSet p = *base_.params;
      sweep::applyPoint(sweep::runPoint(spec_, i), p);
    }
    refuseBadSharedSettings();
    addMetrics(o_, spec_, base_);
    identity_ = identity();
    table_ = sweep::SweepTable(sweep::sweptColumns(spec_));
  }

  // The settings every run shares, prepared once on their own (the swept keys at their --set or
  // default values): a controller, model or plug-in that cannot be used is refused before any run,
  // not found again as a bad_input row at every point. A value only a swept point makes bad stays
  // that point's row.
  void refuseBadSharedSettings() const {
    app::ResolvedRun shared(*base_.params);
    shared.controller = base_.controller;
    shared.duration_s = base_.duration_s;
    shared.dt_s = base_.dt_s;
    try {
      (void)app::prepareRun(entry_, std::move(shared));
    } catch (const std::exception& e) {
      const app::Failure f = app::classifyFailure(e, app::RunStage::kConfiguring);
      if (!f.bad_input) throw;
      throw scenarios::ParamError("the settings every run shares: " + f.message);
    }
  }

  // What makes the sweep's rows what they are: a --resume must be the same sweep (else its table would
  // mix the runs of two), and sweep.json records it.
  nlohmann::json identity() {
    grid_json_ = nlohmann::json::array();
    random_json_ = nlohmann::json::array();
    nlohmann::json metrics_json = nlohmann::json::array();
    for (const auto& g : spec_.grid) grid_json_.push_back({{"key", g.target.column()}, {"spec", g.text}, {"values", g.values}});
    for (const auto& r : spec_.random) random_json_.push_back({{"key", r.target.column()}, {"spec", r.text}});
    for (const auto& m : base_.metrics) metrics_json.push_back(m.text);
    const app::RunRequest& q = o_.request;
    settings_ = {{"duration_s", base_.duration_s}, {"dt_s", base_.dt_s}, {"set", q.sets}, {"config", q.config},
                 {"controller", q.controller}, {"controller_set", q.controller_sets},
                 {"controller_config", q.controller_config}, {"metrics", metrics_json}, {"decimals", o_.decimals}};
    // What the files named there hold, not only their names: a --resume after the file was edited (KI: 30
    // became KI: 5) is another sweep's (their reads were checked, bounded, before the runs).
    const auto digest = [](const std::string& file) {
      return file.empty() ? std::string() : controllers::sha256Of(file, "'" + file + "'");
    };
    settings_["config_sha256"] = digest(q.config);
    settings_["controller_config_sha256"] = digest(q.controller_config);
    if (q.controller.find('/') != std::string::npos) settings_["controller_sha256"] = digest(q.controller);
    return {{"scenario", info_.name}, {"grid", grid_json_}, {"random", random_json_},
            {"samples", spec_.random.empty() ? 0 : spec_.samples}, {"seed", spec_.seed}, {"settings", settings_}};
  }

  // The output folder: locked for the sweep; an earlier sweep.csv is continued (--resume) or replaced
  // only when asked (--fresh), never silently. Rank 0's alone; every rank starts the runs, or none does.
  // Returns an exit code when the sweep ends here, -1 to go on.
  int openOutput() {
    out_ = o_.out.empty() ? fs::path("out") / ("sweep_" + info_.name) : fs::path(o_.out);
    csv_ = out_ / "sweep.csv";
    json_file_ = out_ / "sweep.json";
    std::string refusal;
    if (writer_) {
      try {
        lockOutput();
      } catch (const std::exception& e) {
        refusal = e.what();
      }
    }
    if (mpi_ && !mpi_->allAgree(refusal.empty())) {
      if (writer_) std::cerr << "sweep: error: " << refusal << "\n";
      return app::kExitBadInput;
    }
    if (!refusal.empty()) throw scenarios::ParamError(refusal);
    for (long i = 0; i < n_; ++i) resumed_ += table_.has(i) ? 1 : 0;
    return -1;
  }

  void lockOutput() {
    std::error_code ec;
    if (fs::exists(csv_, ec) && !o_.resume && !o_.fresh) {
      throw scenarios::ParamError(csv_.string() + " exists (an earlier sweep): --resume continues it, --fresh replaces it");
    }
    fs::create_directories(out_, ec);
    if (ec) throw scenarios::ParamError("cannot make the output folder " + out_.string() + ": " + ec.message());
    const int dirfd = open(out_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirfd < 0) throw scenarios::ParamError("cannot open the output folder " + out_.string());
    lock_ = std::make_unique<app::OutputLock>(dirfd, out_.string(), false);
    close(dirfd);
    refusePlantedEntries();
    if (!o_.resume) {
      // --fresh: the earlier table goes now, before sweep.json names this sweep, so that a sweep killed
      // before its first row never leaves another sweep's rows under its own record.
      if (o_.fresh && fs::exists(csv_, ec)) table_.write(csv_.string());
      return;
    }
    if (!fs::exists(csv_, ec)) return;  // nothing to resume: every run is made
    requireOwnRecord();
    table_.load(csv_.string(), n_, [this](long index) {
      std::vector<std::string> cells;
      for (const auto& [key, value] : sweep::runPoint(spec_, index).values) cells.push_back(sweep::cell(value));
      return cells;
    });
  }

  // --resume continues only a table whose sweep.json says it is this sweep's: the scenario, the grid,
  // the draws (seed, samples) and the settings every run shares. Without one (deleted, damaged, not a
  // sweep's record), nothing proves whose rows the table holds.
  void requireOwnRecord() {
    std::string text;
    try {
      text = core::readBoundedFile(json_file_.string(), 64 << 20);
    } catch (const core::FileReadError& e) {
      throw scenarios::ParamError("--resume: " + json_file_.string() + " (the record of the sweep that wrote " + csv_.string() +
                                  ") cannot be read: " + e.what() + "; without it the table's rows cannot be proved this " +
                                  "sweep's: --fresh starts again");
    }
    const nlohmann::json before = nlohmann::json::parse(text, nullptr, false);
    if (!before.is_object()) {
      throw scenarios::ParamError("--resume: " + json_file_.string() + " is not a sweep's record (not a JSON object); without it " +
                                  "the table's rows cannot be proved this sweep's: --fresh starts again");
    }
    for (const auto& [key, value] : identity_.items()) {
      if (key == "settings" && before.contains(key) && before[key].is_object() && value.is_object()) {
        for (const auto& [setting, v] : value.items()) {  // named one by one, not as two whole objects
          if (!before[key].contains(setting) || before[key][setting] != v) {
            throw scenarios::ParamError("--resume: " + json_file_.string() + " was made by another sweep: its settings' " +
                                        setting + " " + (before[key].contains(setting) ? before[key][setting].dump() : "(none)") +
                                        ", this one's " + v.dump() + " (the same options and files continue it; --fresh replaces it)");
          }
        }
      }
      if (!before.contains(key) || before[key] != value) {
        throw scenarios::ParamError("--resume: " + json_file_.string() + " was made by another sweep: its " + key + " " +
                                    (before.contains(key) ? before[key].dump() : std::string("(none)")) + ", this one's " +
                                    value.dump() + " (the same options continue it; --fresh replaces it)");
      }
    }
  }

  // Before any run: the sweep's own names in --out are its files and folders, or absent. A link or a
  // special file there (plots -> /tmp/V, a FIFO as sweep.json) is refused, never followed or opened.
  void refusePlantedEntries() {
    std::vector<std::string> files = {"sweep.csv", "sweep.json"};
    if (!o_.answers_file.empty()) files.push_back(o_.answers_file);
    for (const std::string& f : files) {
      struct stat st {};
      if (::lstat((out_ / f).c_str(), &st) != 0 || S_ISREG(st.st_mode)) continue;
      throw scenarios::ParamError("'" + (out_ / f).string() + "' is " + (S_ISLNK(st.st_mode) ? "a symbolic link" : S_ISDIR(st.st_mode) ? "a folder" : "a special file") +
                                  ", where the sweep writes a file of its own: robosim writes only inside --out and follows no " +
                                  "link there; move it away, or choose another --out");
    }
    try {
      report::requireRealFolder(out_ / "plots");
      if (o_.keep_runs) report::requireRealFolder(out_ / "runs");
    } catch (const std::runtime_error& e) {
      throw scenarios::ParamError(e.what());
    }
  }

  void save() {
    try {
      table_.write(csv_.string());
    } catch (const std::exception& e) {
      write_error_ = e.what();
    }
  }

  // sweep.json: what is swept and how far the sweep got; written before the runs too ("complete":
  // false), so that a sweep killed outright does not leave an earlier one's summary.
  void writeSummary(double wall_s) {
    long counted = 0;
    for (long i = 0; i < n_; ++i) counted += table_.has(i) ? 1 : 0;
    nlohmann::json summary = {{"scenario", info_.name},       {"robosim_version", ROBOSIM_VERSION},
                              {"grid", grid_json_},           {"random", random_json_},
                              {"settings", settings_},        {"samples", spec_.random.empty() ? 0 : spec_.samples},
                              {"seed", spec_.seed},           {"runs", n_},
                              {"runs_done", counted},         {"runs_resumed", resumed_},
                              {"statuses", table_.statusCounts()}, {"jobs", jobs_},
                              {"ranks", mpi_ ? mpi_->size() : 1},  {"wall_s", wall_s},
                              {"machine", machine()},         {"complete", counted == n_}};
    if (g_stop_signal) summary["interrupted_by"] = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
    // Over MPI, a sweep that did not complete says what the other ranks still owed, [] when nothing (a
    // rank killed between two runs): the list is there whenever a run could have been lost.
    if ((mpi_ && mpi_->size() > 1 && counted != n_) || !unreturned_.empty()) summary["unreturned_runs"] = unreturned_;
    try {
      report::writeFileAtomically(json_file_, summary.dump(2) + "\n");
    } catch (const std::exception& e) {
      write_error_ += (write_error_.empty() ? "" : "; ") + std::string(e.what());
    }
  }

  // The runs, on this process's threads or spread over MPI ranks; the table on disk every second, so
  // that an interrupted or killed sweep keeps what was done.
  void runPoints() {
    std::signal(SIGPIPE, SIG_IGN);
    struct sigaction sa {};
    sa.sa_handler = onStop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // Default: every core, shared by the ranks on this machine.
    const char* local_ranks = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const int per_machine = mpi_ && local_ranks ? std::max(1, std::atoi(local_ranks)) : 1;
    jobs_ = o_.jobs > 0 ? o_.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / per_machine);
    progress_ = std::make_unique<sweep::Progress>(n_, resumed_, writer_ ? sweep::Progress::modeFor(o_.quiet) : sweep::Progress::Mode::kQuiet);
    t0_ = std::chrono::steady_clock::now();
    auto last_write = t0_;
    const auto stop = [] { return g_stop_signal != 0; };
    if (writer_) writeSummary(0);
    sweep::PoolCallbacks cb;
    cb.skip = [&](long i) { return table_.has(i); };
    cb.run = [&](long i) {
      const std::string keep = o_.keep_runs ? (out_ / "runs" / std::to_string(i)).string() : std::string();
      sweep::RunRow row = sweep::runOne(base_, sweep::runPoint(spec_, i), stop, keep);
      // A heap that still fragments (glibc's caches on: the user's GLIBC_TUNABLES, or no re-execution;
      // sweep/heap_settings.h) hands its free pages back once more than 512 MB lie free, so that the
      // sweep's memory stays bounded whatever its length.
      if (mallinfo2().fordblks > (512u << 20)) malloc_trim(0);
      return row;
    };
    cb.done = [&](const sweep::RunRow& row) {
      std::lock_guard<std::mutex> hold(rows_mutex_);
      if (row.status == "interrupted") return;  // not a result: run again by --resume
      table_.add(row);
      progress_->advance(row.status != "ok" && row.status != "incomplete");
      const auto now = std::chrono::steady_clock::now();
      if (now - last_write >= std::chrono::seconds(1)) {
        save();
        last_write = now;
      }
    };
    cb.stop = stop;
    cb.unreturned = [&](const std::vector<long>& indices) { unreturned_ = indices; };
    if (mpi_) {
      sweep::runOnMpiRanks(*mpi_, n_, jobs_, cb);
      return;
    }
    // Watched (app/run_watchdog.h): a signal that a run does not heed within 1.5 s (a plug-in inside
    // a call that never returns) ends the sweep with the finished rows written.
    app::Watch watch;
    watch.freeze = false;
    watch.stop_requested = stop;
    watch.take_over = [this] { return endWithFinishedRows(); };
    app::runWatched([&] { sweep::runOnThreads(0, n_, jobs_, cb); }, watch);
  }

  // The sweep ended by its watchdog: the rows finished so far, and sweep.json saying so; the runs that
  // did not return are left to --resume. The rows are held for good (the process ends here).
  int endWithFinishedRows() {
    rows_mutex_.lock();
    save();
    writeSummary(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count());
    const char* signal_name = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
    std::cerr << "sweep: interrupted by " << signal_name << "; a run did not return within 1.5 s (a controller plug-in "
              << "inside a call that does not return), so the sweep ended with the " << table_.size() << " finished rows in "
              << csv_.string() << " (--resume runs the rest)\n";
    if (!write_error_.empty()) std::cerr << "sweep: error while writing outputs: " << write_error_ << "\n";
    return app::exitCodeForSignal(g_stop_signal ? g_stop_signal : SIGTERM);
  }

  int interrupted() {
    std::string owed;
    for (long i : unreturned_) owed += (owed.empty() ? "" : ", ") + std::to_string(i);
    progress_->finish("interrupted by " + std::string(g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM") + "; " + csv_.string() +
                      " keeps the finished runs (--resume continues)" +
                      (owed.empty() ? "" : "; runs handed to other ranks that never came back: " + owed));
    return app::exitCodeForSignal(g_stop_signal);
  }

  // A step after sweep.csv: a refusal (ParamError) is exit 2, another failure exit 4.
  int afterTable(const char* what, const std::function<void()>& step) {
    try {
      step();
      return app::kExitOk;
    } catch (const scenarios::ParamError& e) {
      std::cerr << "sweep: error: " << e.what() << " (" << csv_.string() << " is written)\n";
      return app::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "sweep: error while writing " << what << ": " << e.what() << "\n";
      return app::kExitOutputFailed;
    }
  }

  // The plots of a whole sweep (the values asked for, and the pass/fail map), the variant sheet.
  int finishOutputs() {
    const size_t keys = spec_.grid.size() + spec_.random.size();
    if (keys == 1 || (spec_.grid.size() == 2 && spec_.random.empty()) || !o_.plot.empty() || !o_.boundary.empty()) {
      const int code = afterTable("the plots", [&] { sweep::writeSweepPlots(spec_, table_, o_.plot, info_.name, out_.string(), o_.boundary); });
      if (code != app::kExitOk) return code;
    }
    if (!o_.answers_file.empty()) {
      sweep::AnswerSheetInput sheet;
      sheet.scenario = info_.name;
      sheet.seed_exercise = info_.seed;
      if (const auto* a = report::embeddedSeedAnswers().findScenario(info_.name)) sheet.exercise = a->exercise;
      for (const auto& [name, unit] : asked_) {
        sheet.answers.push_back(name);
        sheet.answer_units.push_back(unit);
      }
      sheet.command = o_.command;
      const int code = afterTable("the variant sheet", [&] {
        report::writeFileAtomically(out_ / o_.answers_file, sweep::answerSheetMarkdown(sheet, spec_, table_, *base_.params));
      });
      if (code != app::kExitOk) return code;
    }
    progress_->finish("wrote " + csv_.string());
    const auto counts = table_.statusCounts();
    const long ok = counts.count("ok") ? counts.at("ok") : 0;
    return o_.check && ok < n_ ? app::kExitCheckFailed : app::kExitOk;
  }

  const Options& o_;
  const sweep::MpiSession* mpi_;
  const bool writer_;
  const scenarios::ScenarioEntry& entry_;  // std::invalid_argument: unknown (bad input)
  const scenarios::ScenarioInfo info_;
  sweep::SweepSpec spec_;
  std::vector<std::pair<std::string, std::string>> asked_;
  long n_ = 0, resumed_ = 0;
  sweep::SweepBase base_;
  nlohmann::json grid_json_, random_json_, settings_, identity_;
  fs::path out_, csv_, json_file_;
  std::mutex rows_mutex_;  // table_ between the runs' threads and the watchdog
  std::unique_ptr<app::OutputLock> lock_;
  sweep::SweepTable table_;
  int jobs_ = 1;
  std::unique_ptr<sweep::Progress> progress_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::string write_error_;
  std::vector<long> unreturned_;  // MPI: runs another rank took and never sent back
};

}  // namespace

int main(int argc, char** argv) {
  sweep::useSweepHeap(argv);  // may re-execute this program, with glibc's small-block caches off
  // Started by mpirun or srun as one of several ranks: the runs are spread over them.
  std::unique_ptr<sweep::MpiSession> mpi;
  if (sweep::startedAsMpiRanks()) mpi = std::make_unique<sweep::MpiSession>(&argc, &argv);
  const bool quiet_rank = mpi && mpi->rank() != 0;
  Options o;
  CLI::App app{"Runs one scenario many times in this process — over a grid of parameter values, or Monte Carlo\n"
               "samples of them — and writes OUT/sweep.csv (one row per run: the swept values, every value of the\n"
               "run's summary, its checks and status) and OUT/sweep.json.",
               "sweep"};
  app.add_option("NAME", o.scenario, "the scenario (robosim --list)")->required();
  // Each repeatable option takes one value per occurrence (--grid A=1,2 --grid B=3,4), so that the
  // scenario's name may come anywhere.
  app.add_option("--grid", o.grid, "KEY=a:b:n (n values from a to b) or KEY=v1,v2,...; KEY[i] for a vector's component; "
                                   "several: the Cartesian product")
      ->allow_extra_args(false);
  app.add_option("--random", o.random, "KEY=uniform(a,b) | normal(mu,sigma) | choice(v1,v2,...), drawn for each of --samples")
      ->allow_extra_args(false);
  app.add_option("--samples", o.samples, "runs per grid point with --random");
  app.add_option("--seed", o.seed, "the random generator's seed (each run's draws depend on it and the run's index only)")
      ->capture_default_str();
  app.add_option("--jobs", o.jobs, "threads (default: all cores)")->check(CLI::Range(1, 1024));
  app.add_option("--out", o.out, "output folder (default: out/sweep_NAME)");
  app.add_flag("--resume", o.resume, "continue the sweep in --out: the runs already in its sweep.csv are not run again");
  app.add_flag("--fresh", o.fresh, "replace an earlier sweep.csv in --out");
  app.add_option("--plot", o.plot, "a value of the runs' summaries to draw into OUT/plots/: against the one swept key, or "
                                   "as a heatmap over two grid keys (repeatable; plots/checks.png, the pass/fail map, always)")
      ->allow_extra_args(false);
  app.add_option("--metric", o.metrics, "NAME=FUNC(COLUMN): a figure of each run's log as a column NAME of sweep.csv, FUNC one "
                                       "of final, max, min, max_abs, rms, overshoot, settling_time (COLUMN,FRACTION: "
                                       "default 0.02), over the last trial (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--boundary", o.boundary, "VALUE or VALUE=LEVEL: where a value of the runs crosses zero (or LEVEL), drawn "
                                           "over the heatmaps (a closed-form boundary, e.g. routh_margin, against what the "
                                           "runs found)");
  app.add_option("--answers", o.answers_file, "NAME: also write OUT/NAME, a Markdown sheet of exam variants — each run's "
                                             "data and answers, kept only when every check of its run passed")
      ->check([](const std::string& s) { return s.empty() ? std::string("a file name") : std::string(); });
  app.add_option("--answer", o.answers, "a value of the runs to print as an answer in the --answers sheet (repeatable; "
                                        "default: the values the exercise's seed prints)")
      ->allow_extra_args(false);
  app.add_option("--decimals", o.decimals, "round each random draw to this many decimal places (a variant sheet then "
                                           "prints exactly the data that ran)")
      ->check(CLI::Range(0, 12));
  app.add_flag("--keep-runs", o.keep_runs, "also write each run's summary.json and log.csv into OUT/runs/INDEX/");
  app.add_flag("--check", o.check, "exit 1 unless every run's status is ok");
  app.add_flag("--quiet", o.quiet, "no progress output");
  app.add_option("--max-runs", o.max_runs, "the most runs a sweep may make")->capture_default_str();
  app::addRunRequestOptions(app, o.request, nullptr, " of every run");
  app.footer("Exit codes: 0 the sweep completed (runs that failed are rows with their status); 1 with --check, a run's\n"
             "status was not ok; 2 bad input (scenario, grid, key, distribution, value out of range, output folder):\n"
             "nothing is run; 4 an output could not be written; 130/143 interrupted by SIGINT/SIGTERM (sweep.csv\n"
             "keeps the finished runs; --resume continues).");
  // The command line as a shell reads it back (the variant sheet records it): arguments with
  // characters the shell treats specially are single-quoted.
  for (int i = 0; i < argc; ++i) {
    std::string a = i == 0 ? "sweep" : argv[i];
    if (a.empty() || a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.,:/=+@%") != std::string::npos) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    o.command += (i ? " " : "") + a;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return quiet_rank ? app::kExitOk : app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (!quiet_rank) std::cerr << "sweep: " << e.what() << "\nRun with --help for usage.\n";
    return app::kExitBadInput;
  }
  // Every rank validates the same arguments the same way: a refusal is every rank's.
  try {
    return Sweep(o, mpi.get()).run();
  } catch (const std::exception& e) {
    if (!quiet_rank) std::cerr << "sweep: error: " << e.what() << "\n";
    return app::kExitBadInput;
  }
}
