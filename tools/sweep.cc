// sweep: many runs of one scenario in one process (README, "Sweeps and Monte Carlo").
//   build/tools/sweep NAME --grid KEY=a:b:n [--grid KEY=v1,v2] [--random KEY=uniform(a,b) --samples N --seed S]
//                     [--set ... --duration ... --controller ...] [--jobs N] [--out DIR] [--resume]
// writes DIR/sweep.csv (one row per run) and DIR/sweep.json (what was swept, the totals, the machine).
#include <fcntl.h>
#include <malloc.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <atomic>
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
#include "app/run_status.h"
#include "app/time_options.h"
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
  std::string scenario, out, duration_s, dt_s, config, controller, controller_config, boundary, answers_file;
  std::vector<std::string> grid, random, sets, controller_sets, plot, metrics, answers;
  int decimals = -1;
  std::string command;  // the command line, for the variant sheet
  long samples = 0, max_runs = 1000000;
  uint64_t seed = 0;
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

// Everything up to the runs, on every rank: what is swept and the shared settings, validated. Only
// rank 0 (`writer`) opens the output folder. Bad input throws.
int run(const Options& o, const sweep::MpiSession* mpi) {
  const bool writer = !mpi || mpi->rank() == 0;
  const scenarios::ScenarioEntry& entry = scenarios::findScenario(o.scenario);  // invalid_argument: unknown
  const std::unique_ptr<scenarios::Scenario> probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();

  // What is swept, validated before any run.
  sweep::SweepSpec spec;
  for (const auto& g : o.grid) spec.grid.push_back(sweep::parseGrid(g));
  for (const auto& r : o.random) spec.random.push_back(sweep::parseRandom(r));
  if (spec.grid.empty() && spec.random.empty()) throw scenarios::ParamError("nothing to sweep: give --grid or --random");
  if (!spec.random.empty() && o.samples < 1) throw scenarios::ParamError("--random needs --samples N (N >= 1)");
  if (spec.random.empty() && o.samples > 0) throw scenarios::ParamError("--samples needs --random");
  spec.samples = std::max(1L, o.samples);
  spec.seed = o.seed;
  spec.decimals = o.decimals;
  if (!o.boundary.empty()) sweep::parseBoundary(o.boundary);
  // The variant sheet: a file in the output folder, and what it answers.
  std::vector<std::pair<std::string, std::string>> asked;
  if (!o.answers_file.empty()) {
    if (o.answers_file.find('/') != std::string::npos || o.answers_file == "." || o.answers_file == ".." ||
        o.answers_file == "sweep.csv" || o.answers_file == "sweep.json") {
      throw scenarios::ParamError("--answers " + o.answers_file + ": a file name, written into the output folder (--out)");
    }
    if (o.answers.empty()) {
      asked = sweep::askedValues(info.name);
      if (asked.empty()) {
        throw scenarios::ParamError("--answers: " + info.name + " records no printed answers (scenarios/" + info.name +
                                    "/seed_answers.yaml): name the values with --answer VALUE");
      }
    } else {
      const auto known = sweep::askedValues(info.name);
      for (const auto& a : o.answers) {
        const auto it = std::find_if(known.begin(), known.end(), [&](const auto& k) { return k.first == a; });
        asked.emplace_back(a, it == known.end() ? "" : it->second);
      }
    }
  } else if (!o.answers.empty()) {
    throw scenarios::ParamError("--answer needs --answers FILE");
  }
  const long n = sweep::runCount(spec, o.max_runs);

  // The settings every run shares, as the scenario binary reads them.
  auto params = std::make_shared<scenarios::ParamSet>(scenarios::makeParamSet(*probe));
  sweep::SweepBase base;
  base.entry = &entry;
  if (!o.config.empty()) {
    const scenarios::ConfigFile file = scenarios::readConfigFile(o.config);
    file.applyTo(*params);
    base.controller.name = file.controller;
    base.controller.config = file.controller_params;
    base.controller.config_path = file.path;
  }
  for (const auto& s : o.sets) params->setAssignment(s);
  if (!o.controller.empty()) base.controller.name = o.controller;
  if (!o.controller_config.empty()) {
    base.controller.controller_config = scenarios::readControllerConfigFile(o.controller_config);
    base.controller.controller_config_path = o.controller_config;
  }
  base.controller.sets = o.controller_sets;
  base.duration_s = app::timeOption("--duration", o.duration_s, info.duration_s);
  base.dt_s = app::timeOption("--dt", o.dt_s, info.dt_s);
  app::checkDurationAndStep(base.duration_s, base.dt_s);
  base.params = params;
  // Every point's values in range before any run: a bad grid is refused whole.
  for (long i = 0; i < n; ++i) {
    scenarios::ParamSet p = *params;
    sweep::applyPoint(sweep::runPoint(spec, i), p);
  }
  // The log's figures, on columns the scenario logs (those of the first run's plan).
  for (const auto& m : o.metrics) {
    base.metrics.push_back(sweep::parseMetric(m));
    for (size_t k = 0; k + 1 < base.metrics.size(); ++k) {
      if (base.metrics[k].name == base.metrics.back().name) throw scenarios::ParamError("--metric " + m + ": a second metric named " + base.metrics.back().name);
    }
    for (const auto& c : sweep::sweptColumns(spec)) {
      if (c == base.metrics.back().name) throw scenarios::ParamError("--metric " + m + ": " + c + " is a swept column");
    }
  }
  if (!base.metrics.empty()) {
    scenarios::ParamSet p = *params;
    sweep::applyPoint(sweep::runPoint(spec, 0), p);
    scenarios::Runner runner(entry.make, p, base.duration_s, base.dt_s, 0, base.controller);
    runner.prepare();
    std::vector<std::string> columns = runner.run().log().columns();
    for (const auto& d : runner.plan().derived) {
      if (!d.own_law_only || runner.exerciseController()) columns.push_back(d.name);
    }
    if (const std::string missing = sweep::missingMetricColumns(base.metrics, columns); !missing.empty()) {
      throw scenarios::ParamError(missing);
    }
  }

  // What makes the sweep's rows what they are: a --resume must be the same sweep (else its table would
  // mix the runs of two), and sweep.json records it.
  nlohmann::json grid_json = nlohmann::json::array(), random_json = nlohmann::json::array(), metrics_json = nlohmann::json::array();
  for (const auto& g : spec.grid) grid_json.push_back({{"key", g.target.column()}, {"spec", g.text}, {"values", g.values}});
  for (const auto& r : spec.random) random_json.push_back({{"key", r.target.column()}, {"spec", r.text}});
  for (const auto& m : base.metrics) metrics_json.push_back(m.text);
  const nlohmann::json settings = {{"duration_s", base.duration_s}, {"dt_s", base.dt_s}, {"set", o.sets}, {"config", o.config},
                                   {"controller", o.controller}, {"controller_set", o.controller_sets},
                                   {"controller_config", o.controller_config}, {"metrics", metrics_json},
                                   {"decimals", o.decimals}};
  const nlohmann::json identity = {{"scenario", info.name}, {"grid", grid_json}, {"random", random_json},
                                   {"samples", spec.random.empty() ? 0 : spec.samples}, {"seed", spec.seed},
                                   {"settings", settings}};

  // The output folder: locked for the sweep; an earlier sweep.csv is continued (--resume) or
  // replaced only when asked (--fresh), never silently. Rank 0's alone.
  const fs::path out = o.out.empty() ? fs::path("out") / ("sweep_" + info.name) : fs::path(o.out);
  const fs::path csv = out / "sweep.csv", json_file = out / "sweep.json";
  std::unique_ptr<app::OutputLock> lock;
  sweep::SweepTable table(sweep::sweptColumns(spec));
  std::string refusal;
  if (writer) {
    try {
      std::error_code ec;
      if (fs::exists(csv, ec) && !o.resume && !o.fresh) {
        throw scenarios::ParamError(csv.string() + " exists (an earlier sweep): --resume continues it, --fresh replaces it");
      }
      fs::create_directories(out, ec);
      if (ec) throw scenarios::ParamError("cannot make the output folder " + out.string() + ": " + ec.message());
      const int dirfd = open(out.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (dirfd < 0) throw scenarios::ParamError("cannot open the output folder " + out.string());
      lock = std::make_unique<app::OutputLock>(dirfd, out.string(), false);
      close(dirfd);
      if (o.resume) {
        // The earlier sweep's record, where it has one: another sweep's rows are not continued.
        std::ifstream earlier(json_file);
        nlohmann::json before = nlohmann::json::parse(earlier, nullptr, false);
        if (earlier && !before.is_discarded() && before.is_object()) {
          for (const auto& [key, value] : identity.items()) {
            if (before.contains(key) && before[key] != value) {
              throw scenarios::ParamError("--resume: " + json_file.string() + " was made by another sweep: its " + key + " " +
                                          before[key].dump() + ", this one's " + value.dump() +
                                          " (the same options continue it; --fresh replaces it)");
            }
          }
        }
        table.load(csv.string());
      }
    } catch (const std::exception& e) {
      refusal = e.what();
    }
  }
  // Every rank starts the runs, or none does.
  if (mpi && !mpi->allAgree(refusal.empty())) {
    if (writer) std::cerr << "sweep: error: " << refusal << "\n";
    return app::kExitBadInput;
  }
  if (!refusal.empty()) throw scenarios::ParamError(refusal);
  long resumed = 0;
  for (long i = 0; i < n; ++i) resumed += table.has(i) ? 1 : 0;

  std::signal(SIGPIPE, SIG_IGN);
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  // Default: every core, shared by the ranks on this machine.
  const char* local_ranks = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int per_machine = mpi && local_ranks ? std::max(1, std::atoi(local_ranks)) : 1;
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / per_machine);
  sweep::Progress progress(n, resumed, writer ? sweep::Progress::modeFor(o.quiet) : sweep::Progress::Mode::kQuiet);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_write = t0;
  std::string write_error;
  const auto save = [&] {
    try {
      table.write(csv.string());
    } catch (const std::exception& e) {
      write_error = e.what();
    }
  };
  const auto stop = [] { return g_stop_signal != 0; };
  std::vector<long> unreturned;  // MPI: runs another rank took and never sent back
  // sweep.json: what is swept and how far the sweep got; written before the runs too ("complete":
  // false), so that a sweep killed outright does not leave an earlier one's summary.
  const auto writeSummary = [&](double wall_s) {
    long counted = 0;
    for (long i = 0; i < n; ++i) counted += table.has(i) ? 1 : 0;
    nlohmann::json summary = {{"scenario", info.name},
                              {"robosim_version", ROBOSIM_VERSION},
                              {"grid", grid_json},
                              {"random", random_json},
                              {"settings", settings},
                              {"samples", spec.random.empty() ? 0 : spec.samples},
                              {"seed", spec.seed},
                              {"runs", n},
                              {"runs_done", counted},
                              {"runs_resumed", resumed},
                              {"statuses", table.statusCounts()},
                              {"jobs", jobs},
                              {"ranks", mpi ? mpi->size() : 1},
                              {"wall_s", wall_s},
                              {"machine", machine()},
                              {"complete", counted == n}};
    if (g_stop_signal) summary["interrupted_by"] = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
    if (!unreturned.empty()) summary["unreturned_runs"] = unreturned;
    try {
      report::writeFileAtomically(json_file, summary.dump(2) + "\n");
    } catch (const std::exception& e) {
      write_error += (write_error.empty() ? "" : "; ") + std::string(e.what());
    }
  };
  if (writer) writeSummary(0);
  sweep::PoolCallbacks cb;
  cb.skip = [&](long i) { return table.has(i); };
  cb.run = [&](long i) {
    const std::string keep = o.keep_runs ? (out / "runs" / std::to_string(i)).string() : std::string();
    sweep::RunRow row = sweep::runOne(base, sweep::runPoint(spec, i), stop, keep);
    // A heap that still fragments (glibc's caches on: the user's GLIBC_TUNABLES, or no re-execution;
    // sweep/heap_settings.h) hands its free pages back once more than 512 MB lie free, so that the
    // sweep's memory stays bounded whatever its length.
    if (mallinfo2().fordblks > (512u << 20)) malloc_trim(0);
    return row;
  };
  cb.done = [&](const sweep::RunRow& row) {
    if (row.status == "interrupted") return;  // not a result: run again by --resume
    table.add(row);
    progress.advance(row.status != "ok" && row.status != "incomplete");
    // The table on disk every second: an interrupted or killed sweep keeps what was done.
    const auto now = std::chrono::steady_clock::now();
    if (now - last_write >= std::chrono::seconds(1)) {
      save();
      last_write = now;
    }
  };
  cb.stop = stop;
  cb.unreturned = [&](const std::vector<long>& indices) { unreturned = indices; };
  if (mpi) {
    sweep::runOnMpiRanks(*mpi, n, jobs, cb);
    if (!writer) return g_stop_signal ? 128 + g_stop_signal : app::kExitOk;
  } else {
    sweep::runOnThreads(0, n, jobs, cb);
  }
  save();
  writeSummary(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  if (!write_error.empty()) {
    std::cerr << "sweep: error while writing outputs: " << write_error << "\n";
    return app::kExitOutputFailed;
  }
  if (g_stop_signal) {
    std::string owed;
    for (long i : unreturned) owed += (owed.empty() ? "" : ", ") + std::to_string(i);
    progress.finish("interrupted by " + std::string(g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM") + "; " + csv.string() +
                    " keeps the finished runs (--resume continues)" +
                    (owed.empty() ? "" : "; runs handed to other ranks that never came back: " + owed));
    return 128 + g_stop_signal;
  }
  // The plots of a whole sweep: the values asked for, and the pass/fail map.
  const size_t keys = spec.grid.size() + spec.random.size();
  if (keys == 1 || (spec.grid.size() == 2 && spec.random.empty()) || !o.plot.empty() || !o.boundary.empty()) {
    try {
      sweep::writeSweepPlots(spec, table, o.plot, info.name, out.string(), o.boundary);
    } catch (const scenarios::ParamError& e) {
      std::cerr << "sweep: error: " << e.what() << " (" << csv.string() << " is written)\n";
      return app::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "sweep: error while writing the plots: " << e.what() << "\n";
      return app::kExitOutputFailed;
    }
  }
  if (!o.answers_file.empty()) {
    sweep::AnswerSheetInput sheet;
    sheet.scenario = info.name;
    sheet.seed_exercise = info.seed;
    if (const auto* a = report::embeddedSeedAnswers().findScenario(info.name)) sheet.exercise = a->exercise;
    for (const auto& [name, unit] : asked) {
      sheet.answers.push_back(name);
      sheet.answer_units.push_back(unit);
    }
    sheet.command = o.command;
    try {
      report::writeFileAtomically(out / o.answers_file, sweep::answerSheetMarkdown(sheet, spec, table, *params));
    } catch (const scenarios::ParamError& e) {
      std::cerr << "sweep: error: " << e.what() << " (" << csv.string() << " is written)\n";
      return app::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "sweep: error while writing the variant sheet: " << e.what() << "\n";
      return app::kExitOutputFailed;
    }
  }
  progress.finish("wrote " + csv.string());
  const auto counts = table.statusCounts();
  const long ok = counts.count("ok") ? counts.at("ok") : 0;
  return o.check && ok < n ? app::kExitCheckFailed : app::kExitOk;
}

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
  app.add_option("--set", o.sets, "a parameter of every run, KEY=VALUE (as the scenario binary's --set)")
      ->allow_extra_args(false);
  app.add_option("--config", o.config, "parameters of every run from a YAML file (as the scenario binary's)");
  app.add_option("--duration", o.duration_s, "simulated time of one trial [s] (default: the scenario's)");
  app.add_option("--dt", o.dt_s, "integration step [s] (default: the scenario's)");
  app.add_option("--controller", o.controller, "another registered controller, or a plug-in's file, for every run");
  app.add_option("--controller-set", o.controller_sets, "a parameter of the controller, KEY=VALUE")
      ->allow_extra_args(false);
  app.add_option("--controller-config", o.controller_config, "the controller's parameters from a YAML file");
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
    return run(o, mpi.get());
  } catch (const std::exception& e) {
    if (!quiet_rank) std::cerr << "sweep: error: " << e.what() << "\n";
    return app::kExitBadInput;
  }
}
