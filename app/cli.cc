#include "app/cli.h"
#include "app/embedded_run.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/output_transaction.h"
#include "app/run_status.h"
#include "app/time_options.h"
#include "core/errors.h"
#include "core/trajectory.h"
#include "app/render_loader.h"
#include "report/html_report.h"
#include "controllers/registry.h"
#include "scenarios/catalog.h"
#include "scenarios/config_file.h"
#include "scenarios/runner.h"

namespace robosim::app {

namespace fs = std::filesystem;
using scenarios::ParamError;

namespace {

struct Options {
  std::string empty_option;  // the first option given an empty string ("--config ''"): refused, not absent
  std::string out;
  std::vector<std::string> sets;
  std::string config;
  std::string controller;                   // --controller NAME; empty: the exercise's own law
  std::vector<std::string> controller_sets;  // --controller-set KEY=VALUE
  std::string controller_config;             // --controller-config FILE
  bool list_params = false;
  std::string duration_s;  // empty: the scenario's default
  std::string dt_s;
  std::string render = "png";
  std::string quality = "final";  // --quality: final (the model's multisampling) | draft (none)
  int width = 1280, height = 720, fps = 30;
  bool check = false;
  bool quiet = false;
  bool wait = false;
  int log_every = 1;
  long max_frames = 36000;  // 20 min at 30 fps: hours of software rendering beyond
  bool force = false;
};


std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

void validateOptions(const Options& o, const scenarios::ScenarioInfo& info, double& duration, double& dt) {
  duration = timeOption("--duration", o.duration_s, info.duration_s);
  dt = timeOption("--dt", o.dt_s, info.dt_s);
  checkDurationAndStep(duration, dt);
  auto bad = [](const std::string& what) { throw ParamError(what); };
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320) bad("--width and --height must be within 16..7680 x 16..4320");
  if (o.width % 2 || o.height % 2) bad("--width and --height must be even (H.264 yuv420p video)");
  if (o.fps < 1 || o.fps > 240) bad("--fps must be within 1..240");
}

// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none has.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onStopSignal(int sig) { g_stop_signal = sig; }

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// The exercise's parameters from --config then --set (into `params`), and the controller's
// selection from --controller, the config file's controller section and --controller-set.
scenarios::ControllerSelection configure(const Options& o, scenarios::ParamSet& params) {
  scenarios::ControllerSelection c;
  if (!o.config.empty()) {
    const scenarios::ConfigFile file = scenarios::readConfigFile(o.config);
    file.applyTo(params);
    c.name = file.controller;
    c.config = file.controller_params;
    c.config_path = file.path;
  }
  for (const auto& s : o.sets) params.setAssignment(s);
  if (!o.controller.empty()) c.name = o.controller;  // the command line wins over the file
  if (!o.controller_config.empty()) {
    c.controller_config = scenarios::readControllerConfigFile(o.controller_config);
    c.controller_config_path = o.controller_config;
  }
  c.sets = o.controller_sets;
  return c;
}

// --list-params: the exercise's parameters and the model quantities they set, then the parameters of
// the controller that would run (the exercise's own law with the exercise's values, or --controller's).
int listParams(const scenarios::ScenarioEntry& entry, const Options& o, scenarios::ParamSet params) {
  const std::unique_ptr<scenarios::Scenario> probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();
  std::unique_ptr<scenarios::Runner> runner;
  try {
    double duration = 0, dt = 0;
    validateOptions(o, info, duration, dt);
    runner = std::make_unique<scenarios::Runner>(entry.make, params, duration, dt, 0, configure(o, params));
    runner->setCostOptions({true, 1});  // listing costs nothing: no cost limit applies
    runner->prepare();
  } catch (const std::exception& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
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
  std::cout << "\nor a controller plug-in of one's own: --controller ./libmine.so (README, \"Your own controller\")\n";
  return kExitOk;
}

}  // namespace

// ---- The stages of a run: parse -> configure -> simulate and evaluate -> write -> status. ----

namespace {

// Parse: the command line into `o`. Returns an exit code when the run ends here (--help, a usage
// error), -1 to go on.
int parseCommandLine(const scenarios::ScenarioInfo& info, int argc, char** argv, Options& o, bool& out_given) {
  CLI::App app(info.description + "\n(seed " + info.seed + "; robot: " + info.robot + ")", info.name);
  app.add_option("--out", o.out, "output folder (default: out/" + info.name + ")")->each([&](const std::string&) { out_given = true; });
  app.add_option("--set", o.sets, "override a parameter, KEY=VALUE; vectors as comma lists (--set q0=0,2); repeatable");
  // An option given as "" is refused, not taken as absent (a script's unset variable).
  const auto notEmpty = [&o](const char* name) {
    return [&o, name](const std::string& v) {
      if (v.empty() && o.empty_option.empty()) o.empty_option = name;
    };
  };
  app.add_option("--config", o.config, "read parameters from a YAML file (same keys); --set wins over it")
      ->each(notEmpty("--config"));
  app.add_option("--controller", o.controller,
                 "run another registered controller on the exercise, or a plug-in's shared library (a path: "
                 "./libmine.so); default: the exercise's own law; --list-params lists its parameters")
      ->each(notEmpty("--controller"));
  app.add_option("--controller-set", o.controller_sets,
                 "set a parameter of the controller, KEY=VALUE (a per-axis gain: one value, or one per axis); repeatable");
  app.add_option("--controller-config", o.controller_config,
                 "read the controller's parameters from a YAML file of KEY: VALUE (--controller-set wins over it)")
      ->each(notEmpty("--controller-config"));
  app.add_flag("--list-params", o.list_params,
               "print every parameter (key, default, unit, meaning), then the controller's; then exit");
  app.add_option("--duration", o.duration_s, "simulated time of one trial [s] (default " + fmt("%g", info.duration_s) + ")")
      ->each(notEmpty("--duration"));
  app.add_option("--dt", o.dt_s, "integration step [s] (default " + fmt("%g", info.dt_s) + ")")->each(notEmpty("--dt"));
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
  app.footer(
      "Outputs in the folder: summary.json, log.csv, final.png, plots/*.png, rollout.mp4.\n"
      "Exit codes: 0 ok; 1 a check failed (with --check); 2 bad input (usage, parameter, model file,\n"
      "controller configuration, unwritable output folder: nothing is written); 3 simulation failure\n"
      "(divergence, a singularity the controller cannot handle: what was computed is written);\n"
      "4 an output could not be written; 130/143 interrupted by SIGINT/SIGTERM (summary status 'interrupted').\n"
      "Parameters: see --list-params.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << info.name << ": " << e.what() << "\nRun with --help for usage.\n";
    return kExitBadInput;
  }
  return -1;
}

// Configure: the options checked, the models loaded and bound, the plan and the controller built, the
// cost limits applied. Throws for bad input (exit 2); nothing is written yet.
std::unique_ptr<scenarios::Runner> configureRun(const scenarios::ScenarioEntry& entry, const scenarios::ScenarioInfo& info,
                                                const Options& o, scenarios::ParamSet& params, const EmbeddedRun* embedded) {
  double duration = 0, dt = 0;
  validateOptions(o, info, duration, dt);
  scenarios::ControllerSelection selection = configure(o, params);
  if (embedded && embedded->controller) {
    selection.factory = embedded->controller;
    selection.implements = embedded->implements;
  }
  auto runner = std::make_unique<scenarios::Runner>(entry.make, params, duration, dt, 0, std::move(selection));
  runner->setCostOptions({o.force, o.log_every});
  runner->prepare();
  const double frames = runner->run().trials() * std::floor(duration * o.fps * info.video_time_scale + 1e-9);
  if ((o.render == "mp4" || o.render == "all") && frames > static_cast<double>(o.max_frames)) {
    throw ParamError("rollout.mp4 would have " + fmt("%.0f", frames) + " frames (trials x duration x fps), above the " +
                     std::to_string(o.max_frames) + " of --max-frames (about " +
                     (o.max_frames < 90 * 30 ? fmt("%.2g", o.max_frames / 30.0) + " s" : fmt("%.0f", o.max_frames / 30.0 / 60) + " min") +
                     " of rendering): lower --fps or --duration, raise --max-frames, or --render png");
  }
  return runner;
}

// Bad input that shows only once the run is under way (a command on a passive dof) and a log column
// a scenario or its pictures read but the log lacks (a programming error): exit 2, like a refusal.
bool isBadInput(const std::exception& e) {
  return dynamic_cast<const core::ConfigError*>(&e) != nullptr || dynamic_cast<const sim::UnknownColumnError*>(&e) != nullptr;
}

// Where the run's wall time went [s], for summary.json "timing".
struct Timing {
  double simulate_s = 0, evaluate_s = 0, log_s = 0;
  render::RenderTiming render;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A message about a staged file, naming the file the user will see (<out>/log.csv, not the stage's).
std::string asUserSees(std::string message, const OutputTransaction& out) {
  const std::string stage = out.stage().string(), dir = out.dir().string();
  for (size_t at; (at = message.find(stage)) != std::string::npos;) message.replace(at, stage.size(), dir);
  return message;
}

// Write: log.csv and the renders into the staging folder. Returns the files written (relative to the
// stage); output errors go to `error`. A render that names a column the log lacks rethrows.
std::vector<std::string> writeOutputs(const scenarios::Runner& runner, const Options& o, OutputTransaction& out,
                                      Timing& timing, std::string& error) {
  const scenarios::Run& run = runner.run();
  const scenarios::ScenarioInfo& info = runner.info();
  std::vector<std::string> written;
  const fs::path stage = out.stage();
  const auto phase = std::chrono::steady_clock::now();
  try {
    run.log().writeCsv((stage / "log.csv").string(), runner.csvRows());
    written.push_back("log.csv");
  } catch (const std::exception& e) {
    error = asUserSees(e.what(), out);
  }
  timing.log_s = secondsSince(phase);
  // Interrupted while simulating: the log and the summary of what was computed, no renders.
  if (o.render == "none" || !error.empty() || g_stop_signal != 0) return written;
  render::RunRenderOptions ro;
  ro.png = o.render == "png" || o.render == "all";
  ro.mp4 = o.render == "mp4" || o.render == "all";
  ro.width = o.width;
  ro.height = o.height;
  ro.fps = o.fps;
  ro.draft = o.quality == "draft";
  ro.time_scale = info.video_time_scale;
  ro.stop = [] { return g_stop_signal != 0; };
  ro.timing = &timing.render;
  if (!o.quiet && ro.mp4) {
    std::cout << info.name << ": rendering rollout.mp4 ("
              << fmt("%.0f", run.trials() * std::floor(run.settings().duration_s * o.fps * info.video_time_scale + 1e-9))
              << " frames at " << o.width << " x " << o.height << ")" << std::endl;
  }
  try {
    // The caption says which law ran when it is not the exercise's own.
    const std::string caption = runner.exerciseController() && !runner.plugin() ? info.name : info.name + " / " + runner.controllerName();
    renderRunInModule(run, runner.visuals(), caption, ro, stage.string(), written);
  } catch (const sim::UnknownColumnError&) {
    throw;
  } catch (const std::exception& e) {
    error = std::string("render: ") + asUserSees(e.what(), out);
  }
  return written;
}

// The one place summary.json is assembled: what the run decided (scenarios::summaryJson), then the
// status, the files and the timing.
nlohmann::json assembleSummary(const scenarios::Runner& runner, const scenarios::Report& report, const RunStatus& status,
                               const std::string& output_error, const std::vector<std::string>& outputs,
                               const Timing& timing, double total_s) {
  nlohmann::json summary = scenarios::summaryJson(runner, report);
  summary["status"] = status.status;
  if (!status.error.empty()) summary["error"] = status.error;
  if (!output_error.empty()) summary["output_error"] = output_error;
  summary["outputs"] = outputs;
  summary["timing"] = {{"simulate_s", timing.simulate_s},
                       {"evaluate_s", timing.evaluate_s},
                       {"log_s", timing.log_s},
                       {"render_setup_s", timing.render.setup_s},
                       {"video_draw_s", timing.render.video_draw_s},
                       {"video_encode_wait_s", timing.render.video_encode_wait_s},
                       {"video_frames", timing.render.video_frames},
                       {"video_frames_layered", timing.render.video_frames_layered},
                       {"video_foreground_share", timing.render.video_foreground_share},
                       {"final_png_s", timing.render.final_png_s},
                       {"plots_s", timing.render.plots_s},
                       {"total_s", total_s}};  // the process until summary.json, start-up included
  return summary;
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

int runScenarioCli(const scenarios::ScenarioEntry& entry, int argc, char** argv, EmbeddedRun* embedded) {
  // An embedding collects what the binary prints on stderr.
  std::ostringstream collected;
  std::ostream& err = embedded ? static_cast<std::ostream&>(collected) : std::cerr;
  struct Collect {
    EmbeddedRun* e;
    std::ostringstream& text;
    ~Collect() {
      if (e) e->messages = text.str();
    }
  } collect{embedded, collected};
  const auto started = std::chrono::steady_clock::now();
  // Beyond a file-size limit (ulimit -f) a write fails with EFBIG, reported with the file's name,
  // rather than killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  // Progress written to a pipe whose reader has gone (`| head`) is dropped (the stream's write
  // fails), rather than the run killed half-way by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  const std::unique_ptr<scenarios::Scenario> probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();

  // Parse.
  Options o;
  bool out_given = false;
  if (const int code = parseCommandLine(info, argc, argv, o, out_given); code >= 0) return code;
  scenarios::ParamSet params = scenarios::makeParamSet(*probe);
  if (o.list_params) return listParams(entry, o, params);
  if (out_given && o.out.empty()) {
    err << info.name << ": error: --out must name a folder, got an empty string\n";
    return kExitBadInput;
  }
  if (!o.empty_option.empty()) {
    err << info.name << ": error: " << o.empty_option << " was given an empty string (leave the option out for its default)\n";
    return kExitBadInput;
  }

  // Configure, then open the output folder: a refusal up to here writes nothing.
  std::unique_ptr<scenarios::Runner> runner;
  std::unique_ptr<OutputTransaction> out;
  try {
    runner = configureRun(entry, info, o, params, embedded);
  } catch (const std::exception& e) {
    err << info.name << ": error: " << e.what() << "\n";
    if (embedded) {
      embedded->error_kind = dynamic_cast<const core::ModelError*>(&e) ? "model" : "param";
      embedded->error = e.what();
    }
    return kExitBadInput;
  }
  try {
    if (!embedded || embedded->write_outputs) {
      out = std::make_unique<OutputTransaction>(o.out.empty() ? fs::path("out") / info.name : fs::path(o.out), o.wait);
    }
  } catch (const std::exception& e) {
    err << info.name << ": error: " << e.what() << "\n";
    if (embedded) {
      embedded->error_kind = "output";
      embedded->error = e.what();
    }
    return kExitBadInput;
  }
  const scenarios::Run& run = runner->run();
  if (!o.quiet) {
    std::cout << info.name << ": simulating " << run.trials() << (run.trials() > 1 ? " trials of " : " trial of ")
              << run.settings().duration_s << " s at dt = " << run.settings().dt_s << " s (log.csv about "
              << fmt("%.2g", runner->estimatedLogBytes() / 1e6) << " MB)" << std::endl;
  }

  // Simulate and evaluate (with the reruns at dt/2, dt/4 that size the tolerances).
  // The embedding's stop request, or SIGINT/SIGTERM's (an embedding keeps its own signal handlers).
  std::function<bool()> stop = [] { return g_stop_signal != 0; };
  std::function<std::string()> reason = [] { return std::string("interrupted by ") + (g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM"); };
  auto stopped = std::make_shared<bool>(false);  // the embedding asked to stop (sticky)
  if (embedded) {
    stop = [embedded, stopped] { return *stopped = *stopped || (embedded->stop && embedded->stop()); };
    reason = [embedded] { return embedded->stop_reason; };
  } else {
    installStopHandlers();
  }
  // The signal that stopped the run: SIGINT's for an embedding's stop.
  const auto stopSignal = [&]() -> int { return embedded ? (*stopped ? SIGINT : 0) : static_cast<int>(g_stop_signal); };
  runner->setStopRequest(stop, reason);
  scenarios::Report report;
  RunOutcome outcome;
  Timing timing;
  auto phase = std::chrono::steady_clock::now();
  try {
    runner->simulate();
    timing.simulate_s = secondsSince(phase);
    phase = std::chrono::steady_clock::now();
    if (!o.quiet && stopSignal() == 0) {
      std::cout << info.name << ": evaluating the checks (reruns at dt/2 and dt/4 size their tolerances)" << std::endl;
    }
    runner->evaluate(report);
  } catch (const scenarios::StopRequested&) {
    outcome.stop_phase = "evaluating the checks";  // the checks evaluated so far are kept
  } catch (const std::exception& e) {
    if (isBadInput(e)) {
      err << info.name << ": error: " << e.what() << "\n";
      if (embedded) {
        embedded->error_kind = "param";
        embedded->error = e.what();
      }
      return kExitBadInput;  // `out` aborts: nothing written, the folders this run made removed
    }
    outcome.evaluation_error = std::string("evaluation failed: ") + e.what();
  }
  // A signal after the simulation and before the outputs came while the checks were evaluated.
  if (!embedded && g_stop_signal != 0 && !runner->interrupted()) outcome.stop_phase = "evaluating the checks";
  timing.evaluate_s = secondsSince(phase);
  // What the run came to, for its status.
  const auto settle = [&] {
    if (embedded) stop();  // a stop the embedding met after the last poll (inside its controller's call)
    outcome.stop_signal = stopSignal();
    outcome.interrupted = runner->interrupted();
    if (!run.completed()) outcome.run_failure = run.failure();
    outcome.failed_checks = report.failed();
    outcome.required_skipped = report.requiredSkipped();
    outcome.check = o.check;
  };
  // The run handed back to the embedding, with the summary it has (or would have) written.
  const auto handBack = [&](nlohmann::json summary) {
    for (const auto& [key, value] : embedded->summary_extra.items()) summary[key] = value;
    embedded->summary = std::move(summary);
    embedded->report = std::make_unique<scenarios::Report>(std::move(report));
    embedded->runner = std::move(runner);
  };
  if (embedded && !embedded->write_outputs) {
    settle();
    const RunStatus status = runStatus(outcome);
    if (status.status == "interrupted") err << info.name << ": " << status.error << "\n";
    if (status.status == "simulation_failed") err << info.name << ": error: " << status.error << "\n";
    handBack(assembleSummary(*runner, report, status, "", {}, timing, secondsSince(started)));
    return status.exit_code;
  }

  // Write everything into the staging folder, summary.json and the page last, then into place.
  std::vector<std::string> files;
  try {
    files = writeOutputs(*runner, o, *out, timing, outcome.output_error);
  } catch (const sim::UnknownColumnError& e) {
    err << info.name << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const bool page = o.render != "none";
  files.insert(files.begin(), "summary.json");
  if (page) files.push_back("report.html");
  for (const std::string& e : out->blockedTargets(files)) {
    outcome.output_error += (outcome.output_error.empty() ? "" : "; ") + e;
  }
  const auto failed = [&](const std::string& error) {
    err << info.name << ": error while writing outputs: " << error << "\n";
    if (out->holdsEarlierRun()) err << info.name << ": the earlier run in " << out->dir().string() << " is kept\n";
    out->abort();
    return kExitOutputFailed;
  };
  // A run whose outputs could not all be written does not replace a whole earlier run.
  if (!outcome.output_error.empty() && out->holdsEarlierRun()) return failed(outcome.output_error);
  if (std::find(files.begin(), files.end(), "summary.json") == files.end()) return failed(outcome.output_error);

  // Status and summary.json, then the run's page (drawn from summary.json and the files beside it, so
  // it is written last; listed in the outputs beforehand, and taken out again if it cannot be).
  settle();
  RunStatus status = runStatus(outcome);
  nlohmann::json summary;
  auto writeSummary = [&] {
    summary = assembleSummary(*runner, report, status, outcome.output_error, files, timing, secondsSince(started));
    if (o.render != "none") summary["render_quality"] = o.quality;  // how the pictures were drawn
    if (embedded) {
      for (const auto& [key, value] : embedded->summary_extra.items()) summary[key] = value;
    }
    // Strings from outside (a model path, a --set text) may hold bytes that are not UTF-8: written
    // with U+FFFD in their place, so that summary.json is always valid JSON.
    out->writeStaged("summary.json", summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  };
  if (status.status == "interrupted") err << info.name << ": " << status.error << "\n";
  if (status.status == "simulation_failed") err << info.name << ": error: " << status.error << "\n";
  if (!outcome.output_error.empty()) {
    err << info.name << ": error while writing outputs: " << outcome.output_error << "\n";
  }
  try {
    writeSummary();
  } catch (const std::exception& e) {
    return failed(e.what());
  }
  if (page && std::find(files.begin(), files.end(), "report.html") != files.end()) {
    try {
      // As it reads from the output folder it is committed to, not the staging folder it is written in.
      report::writeScenarioReport(out->stage(), report::embeddedSeedAnswers(), out->dir());
    } catch (const std::exception& e) {
      if (out->holdsEarlierRun()) return failed(e.what());
      err << info.name << ": error while writing outputs: " << e.what() << "\n";
      files.pop_back();
      outcome.output_error += (outcome.output_error.empty() ? "" : "; ") + std::string(e.what());
      status = runStatus(outcome);
      try {
        writeSummary();
      } catch (const std::exception& e2) {
        return failed(e2.what());
      }
    }
  }
  if (const std::string error = out->commit(files); !error.empty()) {
    err << info.name << ": error while writing outputs: " << error << "\n";
    return kExitOutputFailed;
  }
  out->release();

  if (!o.quiet) printChecks(report, *runner, out->dir());
  if (status.exit_code == kExitCheckFailed && report.requiredSkipped() > 0) {
    err << info.name << ": " << report.requiredSkipped()
              << " check(s) that the default settings evaluate were skipped (see summary.json)\n";
  }
  if (embedded) handBack(summary);
  return status.exit_code;
}

}  // namespace robosim::app
