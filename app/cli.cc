#include "app/cli.h"
#include "app/embedded_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "app/exercise_program.h"
#include "app/output_transaction.h"
#include "app/render_loader.h"
#include "app/run_pipeline.h"
#include "app/run_request.h"
#include "app/run_status.h"
#include "app/run_watchdog.h"
#include "app/exit_guard.h"
#include "app/summary.h"
#include "app/time_options.h"
#include "controllers/registry.h"
#include "report/html_report.h"
#include "scenarios/catalog.h"
#include "scenarios/exercise_loader.h"
#include "scenarios/exercise_plugin.h"
#include "scenarios/runner.h"

namespace robosim::app {

namespace fs = std::filesystem;
using scenarios::ParamError;

namespace {

// The command line: the run request every door shares (run_request.h), and what only the binary has.
struct Options {
  RunRequest request;
  std::string out;
  bool out_given = false;
  bool list_params = false;
  std::string render = "png";
  std::string quality = "final";  // --quality: final (the model's multisampling) | draft (none)
  int width = 1280, height = 720, fps = 30;
  bool check = false;
  bool quiet = false;
  bool wait = false;
  int log_every = 1;
  long max_frames = 36000;  // 20 min at 30 fps: hours of software rendering beyond
  bool force = false;
  std::string timeout;    // --timeout as given (parsed by timeOption: a finite number of seconds > 0)
  bool timeout_given = false;
  double timeout_s = 0;   // 0 = none
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none has.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onStopSignal(int sig) { g_stop_signal = sig; }

// --timeout: the moment the run's time runs out (set before the run's threads start), and whether it has.
std::chrono::steady_clock::time_point g_deadline = std::chrono::steady_clock::time_point::max();
std::atomic<bool> g_timed_out{false};

// A signal came, or --timeout's time ran out (noted once, for every thread that polls).
bool stopRequested() {
  if (g_stop_signal != 0 || g_timed_out.load()) return true;
  if (std::chrono::steady_clock::now() < g_deadline) return false;
  g_timed_out = true;
  return true;
}

// The exit guard (exit_guard.h): while the watched run's thread works, an exit() there (a plug-in's)
// ends the run as a failure, written from where it stood.
std::function<void()> g_on_plugin_exit;
std::thread::id g_watched_thread;

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// The options that only the binary has (the run request's are run_request.cc's).
void addOutputOptions(CLI::App& app, Options& o) {
  app.add_option("--out", o.out, "output folder (default: out/NAME)")->each([&](const std::string&) { o.out_given = true; });
  app.add_flag("--list-params", o.list_params,
               "print every parameter (key, default, unit, meaning), then the controller's; then exit");
  app.add_option("--render", o.render, "none | png (final.png + plots/*.png) | mp4 (rollout.mp4) | all")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "png", "mp4", "all"}));
  app.add_option("--quality", o.quality,
                 "final: frames with the model's multisampling; draft: without, about 1.6x faster to draw in "
                 "software, edges jagged")
      ->capture_default_str()
      ->check(CLI::IsMember({"draft", "final"}));
  app.add_option("--width", o.width, "image width [px], even")->capture_default_str();
  app.add_option("--height", o.height, "image height [px], even")->capture_default_str();
  app.add_option("--fps", o.fps, "video frame rate [1/s]")->capture_default_str();
  app.add_flag("--check", o.check, "exit 1 if a check fails, or if a check the defaults evaluate had to be skipped");
  app.add_flag("--quiet", o.quiet, "no progress output");
  app.add_flag("--wait", o.wait, "if another run writes into --out, wait for it to finish (default: exit 2)");
  app.add_option("--log-every", o.log_every, "log.csv keeps every Nth step of a trial and its last row (checks and plots use all)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000000));
  app.add_option("--max-frames", o.max_frames, "the most frames rollout.mp4 may have (about 30 per second of rendering)")
      ->capture_default_str()
      ->check(CLI::Range(1L, 1000000000L));
  app.add_flag("--force", o.force, "run above the cost limits (1e7 steps, a 2 GB log.csv; not --max-frames)");
  app.add_option("--timeout", o.timeout,
                 "end the run after S seconds of wall time, whatever its controller is doing: exit 124, status "
                 "timed_out, the log up to there (default: none)")
      ->each([&](const std::string&) { o.timeout_given = true; });
}

// Parse: the command line into `o`. Returns an exit code when the run ends here (--help, a usage
// error), -1 to go on.
int parseCommandLine(const scenarios::ScenarioInfo& info, int argc, char** argv, Options& o, std::ostream& err) {
  CLI::App app(info.description + "\n(seed " + info.seed + "; robot: " + info.robot + ")", info.name);
  addRunRequestOptions(app, o.request, &info);
  addOutputOptions(app, o);
  app.footer(
      "Outputs in the folder: summary.json, log.csv, final.png, plots/*.png, rollout.mp4.\n"
      "Exit codes: 0 ok; 1 a check failed (with --check); 2 bad input (usage, parameter, model file,\n"
      "controller configuration, unwritable output folder: nothing is written); 3 simulation failure\n"
      "(divergence, a singularity the controller cannot handle: what was computed is written);\n"
      "4 an output could not be written; 124 --timeout ran out (status 'timed_out'); 130/143 interrupted by\n"
      "SIGINT/SIGTERM (summary status 'interrupted'): both within 2 s, with the log up to there.\n"
      "Parameters: see --list-params.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    err << info.name << ": " << e.what() << "\nRun with --help for usage.\n";
    return kExitBadInput;
  }
  return -1;
}

void validatePictureOptions(const Options& o) {
  auto bad = [](const std::string& what) { throw ParamError(what); };
  if (o.out_given && o.out.empty()) bad("--out must name a folder, got an empty string");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320) bad("--width and --height must be within 16..7680 x 16..4320");
  if (o.width % 2 || o.height % 2) bad("--width and --height must be even (H.264 yuv420p video)");
  if (o.fps < 1 || o.fps > 240) bad("--fps must be within 1..240");
}

// Configure: the request resolved, the options checked, the models loaded and bound, the plan and the
// controller built, the cost limits applied. Throws for bad input (exit 2); nothing is written yet.
std::unique_ptr<scenarios::Runner> configureRun(const scenarios::ScenarioEntry& entry, const scenarios::Scenario& probe,
                                                const Options& o, const EmbeddedRun* embedded, bool costs = true) {
  validatePictureOptions(o);
  ResolvedRun resolved = resolveRunRequest(o.request, probe);
  if (embedded && embedded->controller) {
    resolved.controller.factory = embedded->controller;
    resolved.controller.implements = embedded->implements;
  }
  const double duration = resolved.duration_s;
  // Listing costs nothing: no cost limit applies.
  auto runner = prepareRun(entry, std::move(resolved), costs ? scenarios::CostOptions{o.force, o.log_every} : scenarios::CostOptions{true, 1});
  const scenarios::ScenarioInfo& info = runner->info();
  const double frames = runner->run().trials() * std::floor(duration * o.fps * info.video_time_scale + 1e-9);
  if (costs && (o.render == "mp4" || o.render == "all") && frames > static_cast<double>(o.max_frames)) {
    throw ParamError("rollout.mp4 would have " + fmt("%.0f", frames) + " frames (trials x duration x fps), above the " +
                     std::to_string(o.max_frames) + " of --max-frames (about " +
                     (o.max_frames < 90 * 30 ? fmt("%.2g", o.max_frames / 30.0) + " s" : fmt("%.0f", o.max_frames / 30.0 / 60) + " min") +
                     " of rendering): lower --fps or --duration, raise --max-frames, or --render png");
  }
  return runner;
}

// --list-params: the exercise's parameters and the model quantities they set, then the parameters of
// the controller that would run (the exercise's own law with the exercise's values, or --controller's).
int listParams(const scenarios::ScenarioEntry& entry, const Options& o) {
  const std::unique_ptr<scenarios::Scenario> probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();
  std::unique_ptr<scenarios::Runner> runner;
  try {
    runner = configureRun(entry, *probe, o, nullptr, false);
  } catch (const std::exception& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const scenarios::ParamSet params = resolveRunRequest(o.request, *probe).params;
  params.print(std::cout);
  const auto bindings = probe->bindings(params);
  if (!bindings.empty()) {
    std::cout << "\nModel quantities set by parameters (on the plant and the controller model, unless plant only):\n";
    for (const auto& b : bindings) std::cout << "  " << b.key << " -> " << b.describe() << "\n";
  }
  if (const scenarios::ParamSet* cp = runner->controllerParams()) {
    std::cout << "\nController '" << runner->controllerName() << "' ("
              << (runner->plugin() && runner->exerciseController()
                      ? "a plug-in graded as the exercise's own law; the values are the exercise's"
                  : runner->exerciseController() ? "the exercise's own law; the values are the exercise's"
                                                 : "picked with --controller")
              << "), set with --controller-set KEY=VALUE:\n";
    cp->print(std::cout, true);
  } else {
    std::cout << "\nNo controller: the plant is read at rest.\n";
  }
  if (const controllers::ControllerPluginRecord* p = runner->plugin()) {
    std::cout << "\nPlug-in: " << p->file << " (" << p->name << (p->version.empty() ? "" : " " + p->version)
              << ", sha256 " << p->sha256.substr(0, 16) << "...)\n";
  }
  std::cout << "\nRegistered controllers (--controller NAME):";
  for (const auto& f : controllers::controllerRegistry()) std::cout << " " << f.name;
  std::cout << "\nor a controller plug-in of one's own: --controller ./libmine.so (docs/user/own-controller.md)\n";
  return kExitOk;
}

// A message about a staged file, naming the file the user will see (<out>/log.csv, not the stage's).
std::string asUserSees(std::string message, const OutputTransaction& out) {
  const std::string stage = out.stage().string(), dir = out.dir().string();
  for (size_t at; (at = message.find(stage)) != std::string::npos;) message.replace(at, stage.size(), dir);
  return message;
}

void printChecks(const scenarios::Report& report, const scenarios::Runner& runner, const fs::path& dir) {
  for (const auto& c : report.checks()) {
    if (c.skippedCheck()) {
      std::cout << "  [" << (c.required ? "SKIP" : "n/a ") << "] " << c.name << "  " << c.reason << "\n";
    } else {
      std::cout << "  [" << (c.passed() ? "pass" : "FAIL") << "] " << c.name << "  err " << fmt("%.3g", c.error())
                << (c.passed() ? " <= tol " : " > tol ") << fmt("%.3g", c.tol) << "\n";
    }
  }
  for (const auto& n : report.notes()) std::cout << "  note: " << n << "\n";
  std::cout << runner.info().name << ": " << report.passed() << " passed, " << report.failed() << " failed, "
            << report.skipped() << " skipped; wrote " << dir.string() << "/ (" << fmt("%.2f", runner.wallSeconds())
            << " s of simulation)\n";
}

// One run of the command line (or of an embedding), stage by stage: parse -> configure -> open the
// output folder -> simulate and evaluate -> write (log, pictures, summary.json, the page) -> commit.
class CliRun {
 public:
  CliRun(const scenarios::ScenarioEntry& entry, EmbeddedRun* embedded)
      : entry_(entry), embedded_(embedded), err_(embedded ? static_cast<std::ostream&>(collected_) : std::cerr),
        probe_(entry.make()), info_(probe_->info()) {}
  ~CliRun() {
    if (embedded_) embedded_->messages = collected_.str();
  }

  int run(int argc, char** argv) {
    if (const int code = parseCommandLine(info_, argc, argv, o_, err_); code >= 0) {
      if (embedded_ && code == kExitBadInput) embedded_->status = badInputStatus({true, "param", collected_.str()});
      return code;
    }
    if (o_.list_params) return listParams(entry_, o_);
    if (o_.timeout_given) {
      try {
        if (o_.timeout.empty()) throw ParamError("--timeout was given an empty string (leave the option out for no limit)");
        o_.timeout_s = timeOption("--timeout", o_.timeout, 0);
      } catch (const ParamError& e) {
        return refuse({true, "param", e.what()});
      }
    }
    if (embedded_) {
      // robosim.run: no watchdog and no exit guard (the module is loaded RTLD_LOCAL, so its exit() does
      // not stand in for the C library's): an embedding keeps its process to itself.
      if (!configure()) return kExitBadInput;
      simulate();
    } else if (!configureAndSimulateWatched()) {
      return kExitBadInput;
    }
    if (evaluated_.bad_input) return refuse(*evaluated_.bad_input);  // `out_` aborts: nothing written
    if (embedded_ && !embedded_->write_outputs) return handBackUnwritten();
    return writeAndCommit();
  }

 private:
  // A refused run: the message, the embedding told its kind; nothing is written.
  int refuse(const Failure& f) {
    err_ << info_.name << ": error: " << f.message << "\n";
    if (embedded_) {
      embedded_->error_kind = f.kind == "output" || f.kind == "model" ? f.kind : "param";
      embedded_->error = f.message;
      embedded_->status = badInputStatus(f);
    }
    return badInputStatus(f).exit_code;
  }

  // Configure, then open the output folder: a refusal up to here writes nothing.
  bool configure() {
    try {
      runner_ = configureRun(entry_, *probe_, o_, embedded_);
    } catch (const std::exception& e) {
      refuse(classifyFailure(e, RunStage::kConfiguring));
      return false;
    }
    try {
      if (!embedded_ || embedded_->write_outputs) {
        out_ = std::make_unique<OutputTransaction>(o_.out.empty() ? fs::path("out") / info_.name : fs::path(o_.out), o_.wait);
      }
    } catch (const std::exception& e) {
      refuse(classifyFailure(e, RunStage::kOpeningOutput));
      return false;
    }
    return true;
  }

  // The binary's configure and simulate, watched (run_watchdog.h): a signal or --timeout that the run
  // does not heed within 1.5 s — a controller plug-in inside a call that never returns — ends it
  // here, written whole up to its last finished step. Returns configure()'s verdict.
  bool configureAndSimulateWatched() {
    installStopHandlers();
    if (o_.timeout_s > 0) {
      g_deadline = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o_.timeout_s));
    }
    bool configured = false;
    Watch watch;
    watch.stop_requested = [] { return stopRequested(); };
    watch.take_over = [this] { return takeOverFrozenRun(); };
    watch.abandon = [this] {
      err_ << info_.name << ": " << stopReason() << " while loading or configuring a plug-in that does not return; "
           << "nothing was written\n";
      return stopExitCode();
    };
    runWatched([&] {
      armExitGuard();
      configured = configure();
      if (!configured) return;
      phase_ = kSimulating;
      simulate();
      g_on_plugin_exit = nullptr;
    }, watch);
    disarmExitGuard();
    return configured;
  }

  // exit() on this thread, until disarmed, ends the run through endAfterPluginExit (exit_guard.h).
  void armExitGuard() {
    g_watched_thread = std::this_thread::get_id();
    g_on_plugin_exit = [this] { endAfterPluginExit(); };
    setExitGuard([] {
      if (!g_on_plugin_exit || std::this_thread::get_id() != g_watched_thread) return;
      const std::function<void()> end = std::move(g_on_plugin_exit);
      g_on_plugin_exit = nullptr;
      end();  // ends the process
    });
  }
  void disarmExitGuard() {
    g_on_plugin_exit = nullptr;
    setExitGuard(nullptr);
  }

  // exit() called on the run's thread (by a plug-in: robosim's own code never calls it): loading or
  // configuring, bad input with nothing written (exit 2); later, a simulation failure written up to
  // the last finished step (exit 3). Never returns.
  [[noreturn]] void endAfterPluginExit() {
    const std::string why = "a controller plug-in called exit() (a plug-in must return, or throw)";
    int code = kExitBadInput;
    if (phase_ == kConfiguring || !runner_) {
      err_ << info_.name << ": error: " << why << " while it was loaded or configured: nothing was written\n";
      if (out_) out_->abort();
    } else {
      ending_after_exit_ = true;
      if (phase_ == kSimulating) {
        runner_->markFailedWhileFrozen(why + " while the run simulated, stopped");
        evaluated_ = Evaluated{};
      } else {
        evaluated_ = Evaluated{};
        evaluated_.evaluation_error = "evaluation failed: " + why + " while the checks were evaluated";
      }
      outcome_ = outcomeOf(*runner_, evaluated_);
      code = writeAndCommit();
    }
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(code);
  }

  std::string stopReason() const {
    if (g_timed_out) return "timed out after " + fmt("%g", o_.timeout_s) + " s (--timeout)";
    return std::string("interrupted by ") + (g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
  }
  int stopExitCode() const { return g_timed_out ? kExitTimedOut : exitCodeForSignal(g_stop_signal ? g_stop_signal : SIGTERM); }

  // The run frozen at the plug-in gate, its thread inside a plug-in call: written as interrupted (or
  // timed out) up to its last finished step; the evaluation, if it had begun, loses its checks.
  int takeOverFrozenRun() {
    const std::string stuck = "; the controller plug-in did not return within 1.5 s, so robosim ended the run";
    if (phase_ == kConfiguring || !runner_) {
      err_ << info_.name << ": " << stopReason() << " while configuring" << stuck << ": nothing was written\n";
      if (out_) out_->abort();
      return stopExitCode();
    }
    if (phase_ == kSimulating) {
      runner_->markStoppedWhileFrozen(stopReason() + stuck);
      evaluated_ = Evaluated{};
      timing_.simulate_s = secondsSince(started_);
    } else {
      err_ << info_.name << ": " << stopReason() << " while evaluating the checks" << stuck << "; the checks are not written\n";
      evaluated_ = Evaluated{};
      evaluated_.stopped_while_evaluating = true;
    }
    outcome_ = outcomeOf(*runner_, evaluated_);
    return writeAndCommit();
  }

  // Simulate and evaluate (with the reruns at dt/2, dt/4 that size the tolerances), stoppable by
  // SIGINT/SIGTERM or the embedding's stop request (an embedding keeps its own signal handlers).
  void simulate() {
    const scenarios::Run& run = runner_->run();
    if (!o_.quiet) {
      std::cout << info_.name << ": simulating " << run.trials() << (run.trials() > 1 ? " trials of " : " trial of ")
                << run.settings().duration_s << " s at dt = " << run.settings().dt_s << " s (log.csv about "
                << fmt("%.2g", runner_->estimatedLogBytes() / 1e6) << " MB)" << std::endl;
    }
    std::function<bool()> stop = [] { return stopRequested(); };
    std::function<std::string()> reason = [this] { return stopReason(); };
    if (embedded_) {
      EmbeddedRun* e = embedded_;
      auto stopped = stopped_;
      stop = [e, stopped] { return *stopped = *stopped || (e->stop && e->stop()); };
      reason = [e] { return e->stop_reason; };
    }
    runner_->setStopRequest(stop, reason);
    evaluated_ = simulateAndEvaluate(*runner_, [this] {
      phase_ = kEvaluating;
      if (!o_.quiet && stopSignal() == 0) {
        std::cout << info_.name << ": evaluating the checks (reruns at dt/2 and dt/4 size their tolerances)" << std::endl;
      }
    });
    timing_.simulate_s = evaluated_.simulate_s;
    timing_.evaluate_s = evaluated_.evaluate_s;
    outcome_ = outcomeOf(*runner_, evaluated_);
    // A signal after the simulation and before the outputs came while the checks were evaluated.
    if (!embedded_ && stopRequested() && !runner_->interrupted()) outcome_.stop_phase = "evaluating the checks";
  }

  // The signal that stopped the run: SIGINT's for an embedding's stop.
  int stopSignal() const { return embedded_ ? (*stopped_ ? SIGINT : 0) : static_cast<int>(g_stop_signal); }

  // What the run came to, for its status.
  RunStatus settle() {
    if (embedded_ && embedded_->stop && !*stopped_) *stopped_ = embedded_->stop();  // a stop met after the last poll
    outcome_.stop_signal = stopSignal();
    if (!embedded_ && g_timed_out) outcome_.timed_out_s = o_.timeout_s;
    outcome_.check = o_.check;
    return runStatus(outcome_);
  }

  void reportStatus(const RunStatus& status) {
    if (status.status == "interrupted" || status.status == "timed_out") err_ << info_.name << ": " << status.error << "\n";
    if (status.status == "simulation_failed") err_ << info_.name << ": error: " << status.error << "\n";
  }

  nlohmann::json summary(const RunStatus& status) {
    timing_.total_s = secondsSince(started_);
    SummaryFiles f{files_, outcome_.output_error, o_.render != "none" && out_ ? o_.quality : ""};
    return buildSummary(entry_, *runner_, evaluated_.report, status, f, timing_,
                        embedded_ ? embedded_->summary_extra : nlohmann::json::object());
  }

  // The run handed back to the embedding, with the summary it has (or would have) written.
  void handBack(nlohmann::json summary, const RunStatus& status) {
    embedded_->status = status;
    embedded_->summary = std::move(summary);
    embedded_->report = std::make_unique<scenarios::Report>(std::move(evaluated_.report));
    embedded_->runner = std::move(runner_);
  }

  int handBackUnwritten() {
    const RunStatus status = settle();
    reportStatus(status);
    handBack(summary(status), status);
    return status.exit_code;
  }

  // Write: log.csv and the renders into the staging folder (files_); output errors to outcome_.
  // A render that names a column the log lacks is bad input (rethrown).
  void writeLogAndPictures() {
    const scenarios::Run& run = runner_->run();
    const fs::path stage = out_->stage();
    const auto phase = std::chrono::steady_clock::now();
    try {
      run.log().writeCsv((stage / "log.csv").string(), runner_->csvRows());
      files_.push_back("log.csv");
    } catch (const std::exception& e) {
      outcome_.output_error = asUserSees(e.what(), *out_);
    }
    timing_.log_s = secondsSince(phase);
    // Interrupted while simulating: the log and the summary of what was computed, no renders.
    if (o_.render == "none" || !outcome_.output_error.empty() || (!embedded_ && stopRequested()) || ending_after_exit_) return;
    render::RunRenderOptions ro;
    ro.png = o_.render == "png" || o_.render == "all";
    ro.mp4 = o_.render == "mp4" || o_.render == "all";
    ro.width = o_.width;
    ro.height = o_.height;
    ro.fps = o_.fps;
    ro.draft = o_.quality == "draft";
    ro.time_scale = info_.video_time_scale;
    ro.stop = [] { return stopRequested(); };
    ro.timing = &timing_.render;
    if (!o_.quiet && ro.mp4) {
      std::cout << info_.name << ": rendering rollout.mp4 ("
                << fmt("%.0f", run.trials() * std::floor(run.settings().duration_s * o_.fps * info_.video_time_scale + 1e-9))
                << " frames at " << o_.width << " x " << o_.height << ")" << std::endl;
    }
    try {
      // The caption says which law ran when it is not the exercise's own.
      const std::string caption =
          runner_->exerciseController() && !runner_->plugin() ? info_.name : info_.name + " / " + runner_->controllerName();
      renderRunInModule(run, runner_->visuals(), caption, ro, stage.string(), files_);
    } catch (const sim::UnknownColumnError&) {
      throw;
    } catch (const std::exception& e) {
      outcome_.output_error = std::string("render: ") + asUserSees(e.what(), *out_);
    }
  }

  // An output that could not be written: the earlier run kept, exit 4.
  int failed(const std::string& error) {
    err_ << info_.name << ": error while writing outputs: " << error << "\n";
    if (out_->holdsEarlierRun()) err_ << info_.name << ": the earlier run in " << out_->dir().string() << " is kept\n";
    out_->abort();
    if (embedded_) embedded_->status = RunStatus{"output_failed", error, kExitOutputFailed, "output"};
    return kExitOutputFailed;
  }

  void addOutputError(const std::string& e) { outcome_.output_error += (outcome_.output_error.empty() ? "" : "; ") + e; }

  // Everything into the staging folder, summary.json and the page last, then into place.
  int writeAndCommit() {
    try {
      writeLogAndPictures();
    } catch (const sim::UnknownColumnError& e) {
      return refuse(classifyFailure(e, RunStage::kRunning));
    }
    const bool page = o_.render != "none";
    files_.insert(files_.begin(), "summary.json");
    if (page) files_.push_back("report.html");
    for (const std::string& e : out_->blockedTargets(files_)) addOutputError(e);
    // A run whose outputs could not all be written does not replace a whole earlier run.
    if (!outcome_.output_error.empty() && out_->holdsEarlierRun()) return failed(outcome_.output_error);
    if (std::find(files_.begin(), files_.end(), "summary.json") == files_.end()) return failed(outcome_.output_error);
    RunStatus status = settle();
    reportStatus(status);
    if (!outcome_.output_error.empty()) err_ << info_.name << ": error while writing outputs: " << outcome_.output_error << "\n";
    nlohmann::json written;
    try {
      written = summary(status);
      out_->writeStaged("summary.json", summaryText(written));
    } catch (const std::exception& e) {
      return failed(e.what());
    }
    if (page && std::find(files_.begin(), files_.end(), "report.html") != files_.end()) {
      if (const int code = writePage(status, written); code != kExitOk) return code;
    }
    if (const std::string error = out_->commit(files_); !error.empty()) {
      err_ << info_.name << ": error while writing outputs: " << error << "\n";
      if (embedded_) embedded_->status = RunStatus{"output_failed", error, kExitOutputFailed, "output"};
      return kExitOutputFailed;
    }
    out_->release();
    if (!o_.quiet) printChecks(evaluated_.report, *runner_, out_->dir());
    if (status.exit_code == kExitCheckFailed && evaluated_.report.requiredSkipped() > 0) {
      err_ << info_.name << ": " << evaluated_.report.requiredSkipped()
           << " check(s) that the default settings evaluate were skipped (see summary.json)\n";
    }
    if (embedded_) handBack(written, status);
    // A signal during the commit or the lines above: the folder holds the whole run, but the run was
    // asked to stop, and the exit code says so.
    if (!embedded_ && status.status != "interrupted" && status.status != "timed_out" && stopRequested()) {
      err_ << info_.name << ": " << stopReason() << " after the run was written: " << out_->dir().string()
           << " holds the whole run\n";
      return stopExitCode();
    }
    return status.exit_code;
  }

  // The run's page, drawn from summary.json and the files beside it (so written last; listed in the
  // outputs beforehand, and taken out again if it cannot be). Returns kExitOk or the exit code.
  int writePage(RunStatus& status, nlohmann::json& written) {
    try {
      // As it reads from the output folder it is committed to, not the staging folder it is written in.
      report::writeScenarioReport(out_->stage(), report::embeddedSeedAnswers(), out_->dir());
      return kExitOk;
    } catch (const std::exception& e) {
      const std::string error = asUserSees(e.what(), *out_);  // the folder the user sees, not the stage
      if (out_->holdsEarlierRun()) return failed(error);
      err_ << info_.name << ": error while writing outputs: " << error << "\n";
      files_.pop_back();
      addOutputError(error);
      status = runStatus(outcome_);
    }
    try {
      written = summary(status);
      out_->writeStaged("summary.json", summaryText(written));
    } catch (const std::exception& e2) {
      return failed(e2.what());
    }
    return kExitOk;
  }

  const scenarios::ScenarioEntry& entry_;
  EmbeddedRun* embedded_;
  std::ostringstream collected_;  // an embedding's stderr
  std::ostream& err_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::unique_ptr<scenarios::Scenario> probe_;
  scenarios::ScenarioInfo info_;
  Options o_;
  std::unique_ptr<scenarios::Runner> runner_;
  std::unique_ptr<OutputTransaction> out_;
  std::shared_ptr<bool> stopped_ = std::make_shared<bool>(false);  // the embedding asked to stop (sticky)
  Evaluated evaluated_;
  RunOutcome outcome_;
  RunTiming timing_;
  std::vector<std::string> files_;  // written into the stage, relative to it
  // Where the watched run is (the watchdog reads it once the run is frozen).
  enum Phase { kConfiguring, kSimulating, kEvaluating };
  std::atomic<int> phase_{kConfiguring};
  bool ending_after_exit_ = false;  // written from the exit guard: no renders (the process is ending)
};

}  // namespace

int runScenarioCli(const std::string& name, int argc, char** argv) {
  const scenarios::ScenarioEntry* found = nullptr;
  try {
    found = &scenarios::findScenario(name);
  } catch (const std::invalid_argument& e) {
    std::cerr << "robosim: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return runScenarioCli(*found, argc, argv);
}

int runScenarioCli(const scenarios::ScenarioEntry& entry, int argc, char** argv) {
  return runScenarioCli(entry, argc, argv, nullptr);
}

int runProgramScenarioCli(const std::string& name, std::unique_ptr<scenarios::Scenario> (*factory)(), int argc, char** argv) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const std::string dir = ec ? fs::current_path(ec).string() : exe.parent_path().string();
  scenarios::ScenarioEntry entry{name, [factory, dir] { return scenarios::relocatedScenario(factory(), dir); }, "", "", ""};
  return runScenarioCli(entry, argc, argv, nullptr);
}

int runExerciseProgram(void (*describe)(scenarios::ExercisePlugin*), int argc, char** argv) {
  scenarios::ExercisePlugin plugin;
  describe(&plugin);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path beside = ec ? fs::current_path(ec) : exe.parent_path();
  const std::string dir = (beside / plugin.model_dir).lexically_normal().string();
  scenarios::ScenarioEntry entry{plugin.name, [make = plugin.make, dir] { return scenarios::relocatedScenario(make(), dir); },
                                 "", "", ""};
  return runScenarioCli(entry, argc, argv, nullptr);
}

int runScenarioCli(const scenarios::ScenarioEntry& entry, int argc, char** argv, EmbeddedRun* embedded) {
  // Beyond a file-size limit (ulimit -f) a write fails with EFBIG, reported with the file's name,
  // rather than killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  // Progress written to a pipe whose reader has gone (`| head`) is dropped (the stream's write
  // fails), rather than the run killed half-way by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  CliRun run(entry, embedded);
  return run.run(argc, argv);
}

}  // namespace robosim::app
