#include "app/cli.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/output_lock.h"
#include "core/errors.h"
#include "core/trajectory.h"
#include "render/run_renderer.h"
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
  std::string out;
  std::vector<std::string> sets;
  std::string config;
  std::string controller;                   // --controller NAME; empty: the exercise's own law
  std::vector<std::string> controller_sets;  // --controller-set KEY=VALUE
  bool list_params = false;
  std::string duration_s;  // empty: the scenario's default
  std::string dt_s;
  std::string render = "png";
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

// A time option: a finite number > 0 in decimal notation, or the default when not given.
double timeOption(const std::string& name, const std::string& text, double def) {
  if (text.empty()) return def;
  double v = 0;
  if (const char* problem = scenarios::numberProblem(text, v)) {
    throw ParamError(name + " must be a number of seconds: '" + text + "' " + problem);
  }
  if (!std::isfinite(v) || !(v > 0)) throw ParamError(name + " must be a finite number > 0 s, got " + text);
  return v;
}

void validateOptions(const Options& o, const scenarios::ScenarioInfo& info, double& duration, double& dt) {
  duration = timeOption("--duration", o.duration_s, info.duration_s);
  dt = timeOption("--dt", o.dt_s, info.dt_s);
  auto bad = [](const std::string& what) { throw ParamError(what); };
  if (dt > duration) bad("--dt (" + fmt("%g", dt) + " s) exceeds --duration (" + fmt("%g", duration) + " s)");
  const double steps = duration / dt;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps) {
    bad("--duration (" + fmt("%g", duration) + " s) must be a whole multiple of --dt (" + fmt("%g", dt) + " s): " +
        fmt("%.6g", steps) + " steps");
  }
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

// Moves a staged run's files into the output folder, each by rename (atomic on one file system):
// a folder holds the earlier run's files until the new ones are complete. Returns the errors.
// `files` keeps the ones moved.
std::string moveIntoPlace(const fs::path& stage, const fs::path& dir, std::vector<std::string>& files) {
  std::string errors;
  std::vector<std::string> moved;
  for (const std::string& f : files) {
    std::error_code ec;
    fs::create_directories((dir / f).parent_path(), ec);
    fs::rename(stage / f, dir / f, ec);
    if (ec) {
      errors += (errors.empty() ? "" : "; ") + ("cannot write " + (dir / f).string() + ": " + ec.message());
    } else {
      moved.push_back(f);
    }
  }
  files = moved;
  return errors;
}

// Removes folders a refused run created, innermost first; only empty ones (fs::remove does not
// remove a folder with something in it), so nothing another process put there is lost.
void removeCreatedFolders(const std::vector<fs::path>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
}

// Creates the output folder and proves it writable, before anything is computed. Returns the
// folders it created, outermost first, so that a run refused afterwards can remove them again.
std::vector<fs::path> prepareOutDir(const fs::path& dir) {
  std::vector<fs::path> created;
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty() && !fs::exists(p); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    removeCreatedFolders(created);
    throw ParamError("cannot create output folder '" + dir.string() + "': " + (ec ? ec.message() : "not a directory"));
  }
  // A file written and flushed through the system calls, so the reason of a failure is known.
  const fs::path probe = dir / ".robosim-write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const bool wrote = fd >= 0 && ::write(fd, "x", 1) == 1 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  fs::remove(probe, ec);
  if (!wrote) {
    removeCreatedFolders(created);
    throw ParamError("output folder '" + dir.string() + "' is not writable: " + std::strerror(err));
  }
  return created;
}

// Removes outputs of an earlier run that this run does not rewrite, so a folder never mixes two runs:
// the fixed files, and the plots the earlier run's summary.json lists as its own (other files in
// plots/, a user's, stay).
void removeStaleOutputs(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> plots;
  if (fs::is_regular_file(dir / "summary.json", ec)) try {
    std::ifstream f(dir / "summary.json");
    const nlohmann::json previous = nlohmann::json::parse(f, nullptr, false);
    if (previous.is_object() && previous.contains("outputs") && previous["outputs"].is_array()) {
      for (const auto& o : previous["outputs"]) {
        if (!o.is_string()) continue;
        const fs::path p = o.get<std::string>();
        // Only plain names under plots/: a hand-edited summary cannot point outside the folder.
        if (p.parent_path() == "plots" && p.extension() == ".png" && p.filename() != "..") plots.push_back(dir / p);
      }
    }
  } catch (const std::exception&) {
    // An unreadable earlier summary: its plots stay (they may not be ours).
  }
  for (const char* f : {"summary.json", "log.csv", "final.png", "rollout.mp4", "report.html"}) fs::remove(dir / f, ec);
  for (const fs::path& p : plots) fs::remove(p, ec);
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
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
              << (runner->exerciseController() ? "the exercise's own law; the values are the exercise's"
                                               : "picked with --controller")
              << "), set with --controller-set KEY=VALUE:\n";
    cp->print(std::cout, true);
  } else {
    std::cout << "\nNo controller: the plant is read at rest.\n";
  }
  std::cout << "\nRegistered controllers (--controller NAME):";
  for (const auto& f : controllers::controllerRegistry()) std::cout << " " << f.name;
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

int runScenarioCli(const std::string& name, int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // Beyond a file-size limit (ulimit -f) a write fails with EFBIG, reported with the file's name,
  // rather than killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  const scenarios::ScenarioEntry* found = nullptr;
  try {
    found = &scenarios::findScenario(name);
  } catch (const std::invalid_argument& e) {
    std::cerr << "robosim: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const scenarios::ScenarioEntry& entry = *found;
  const std::unique_ptr<scenarios::Scenario> probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();
  Options o;
  CLI::App app(info.description + "\n(seed " + info.seed + "; robot: " + info.robot + ")", info.name);
  bool out_given = false;
  app.add_option("--out", o.out, "output folder (default: out/" + info.name + ")")->each([&](const std::string&) { out_given = true; });
  app.add_option("--set", o.sets, "override a parameter, KEY=VALUE; vectors as comma lists (--set q0=0,2); repeatable");
  app.add_option("--config", o.config, "read parameters from a YAML file (same keys); --set wins over it");
  app.add_option("--controller", o.controller,
                 "run another registered controller on the exercise (default: the exercise's own law; "
                 "--list-params lists its parameters)");
  app.add_option("--controller-set", o.controller_sets,
                 "set a parameter of the controller, KEY=VALUE (a per-axis gain: one value, or one per axis); repeatable");
  app.add_flag("--list-params", o.list_params,
               "print every parameter (key, default, unit, meaning), then the controller's; then exit");
  app.add_option("--duration", o.duration_s, "simulated time of one trial [s] (default " + fmt("%g", info.duration_s) + ")");
  app.add_option("--dt", o.dt_s, "integration step [s] (default " + fmt("%g", info.dt_s) + ")");
  app.add_option("--render", o.render, "none | png (final.png + plots/*.png) | mp4 (rollout.mp4) | all")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "png", "mp4", "all"}));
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

  scenarios::ParamSet params = scenarios::makeParamSet(*probe);
  if (o.list_params) return listParams(entry, o, params);

  if (out_given && o.out.empty()) {
    std::cerr << info.name << ": error: --out must name a folder, got an empty string\n";
    return kExitBadInput;
  }
  const fs::path out_dir = o.out.empty() ? fs::path("out") / info.name : fs::path(o.out);
  std::unique_ptr<scenarios::Runner> runner;
  std::unique_ptr<OutputLock> lock;  // held until the run's files are written
  std::vector<fs::path> created;     // output folders this run created (removed if it is refused)
  try {
    double duration = 0, dt = 0;
    validateOptions(o, info, duration, dt);
    runner = std::make_unique<scenarios::Runner>(entry.make, params, duration, dt, 0, configure(o, params));
    runner->setCostOptions({o.force, o.log_every});
    runner->prepare();
    const double frames = runner->run().trials() * std::floor(duration * o.fps * info.video_time_scale + 1e-9);
    if ((o.render == "mp4" || o.render == "all") && frames > static_cast<double>(o.max_frames)) {
      throw ParamError("rollout.mp4 would have " + fmt("%.0f", frames) + " frames (trials x duration x fps), above the " +
                       std::to_string(o.max_frames) + " of --max-frames (about " + fmt("%.0f", o.max_frames / 30.0 / 60) +
                       " min of rendering): lower --fps or --duration, raise --max-frames, or --render png");
    }
    created = prepareOutDir(out_dir);
    lock = std::make_unique<OutputLock>(out_dir.string(), o.wait);
    // Staging folders of runs that were killed (the lock is ours: no run is using them).
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out_dir, ec)) {
      if (e.path().filename().string().rfind(".staging-", 0) == 0) fs::remove_all(e.path(), ec);
    }
  } catch (const std::exception& e) {
    lock.reset();
    removeCreatedFolders(created);
    std::cerr << info.name << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }

  const scenarios::Run& run = runner->run();
  if (!o.quiet) {
    std::cout << info.name << ": simulating " << run.trials() << (run.trials() > 1 ? " trials of " : " trial of ")
              << run.settings().duration_s << " s at dt = " << run.settings().dt_s << " s (log.csv about "
              << fmt("%.2g", runner->estimatedLogBytes() / 1e6) << " MB)" << std::endl;
  }
  installStopHandlers();
  runner->setStopRequest([] { return g_stop_signal != 0; },
                         [] { return std::string("interrupted by ") + (g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM"); });
  scenarios::Report report;
  std::string eval_error;
  nlohmann::json timing = nlohmann::json::object();  // where the run's wall time went [s]
  auto phase = std::chrono::steady_clock::now();
  try {
    runner->simulate();
    timing["simulate_s"] = since(phase);
    phase = std::chrono::steady_clock::now();
    runner->evaluate(report);  // with the reruns at dt/2, dt/4 that size the tolerances
  } catch (const std::exception& e) {
    // Bad input found while running (a command on a passive dof) and a misspelt log column are
    // exit 2, like every refused run: nothing is written, the folders this run made are removed.
    if (dynamic_cast<const core::ConfigError*>(&e) || dynamic_cast<const sim::UnknownColumnError*>(&e)) {
      std::cerr << info.name << ": error: " << e.what() << "\n";
      lock.reset();
      removeCreatedFolders(created);
      return kExitBadInput;
    }
    eval_error = std::string("evaluation failed: ") + e.what();
  }
  timing["evaluate_s"] = since(phase);

  int code = kExitOk;
  nlohmann::json summary = scenarios::summaryJson(*runner, report);
  std::vector<std::string> written;
  std::string output_error;
  // Everything is written into a staging folder and moved into place at the end.
  const fs::path stage = out_dir / (".staging-" + std::to_string(::getpid()));
  {
    std::error_code ec;
    fs::create_directories(stage, ec);
    if (ec) output_error = "cannot create " + stage.string() + ": " + ec.message();
  }
  phase = std::chrono::steady_clock::now();
  try {
    if (output_error.empty()) {
      run.log().writeCsv((stage / "log.csv").string(), runner->csvRows());
      written.push_back("log.csv");
    }
  } catch (const std::exception& e) {
    output_error = e.what();
  }
  timing["log_s"] = since(phase);
  render::RenderTiming render_timing;
  // Interrupted while simulating: the log and the summary of what was computed, no renders.
  if (o.render != "none" && output_error.empty() && g_stop_signal == 0) {
    render::RunRenderOptions ro;
    ro.png = o.render == "png" || o.render == "all";
    ro.mp4 = o.render == "mp4" || o.render == "all";
    ro.width = o.width;
    ro.height = o.height;
    ro.fps = o.fps;
    ro.time_scale = info.video_time_scale;
    ro.stop = [] { return g_stop_signal != 0; };
    ro.timing = &render_timing;
    if (!o.quiet && ro.mp4) {
      std::cout << info.name << ": rendering rollout.mp4 (" << fmt("%.0f", run.trials() * std::floor(run.settings().duration_s * o.fps * info.video_time_scale + 1e-9))
                << " frames at " << o.width << " x " << o.height << ")" << std::endl;
    }
    try {
      // The caption says which law ran when it is not the exercise's own.
      const std::string caption =
          runner->exerciseController() ? info.name : info.name + " / " + runner->controllerName();
      render::renderRun(run, runner->visuals(), caption, ro, stage.string(), written);
    } catch (const sim::UnknownColumnError& e) {
      // The pictures name a column the log lacks: a programming error, not a failed output.
      std::cerr << info.name << ": error: " << e.what() << "\n";
      std::error_code ec;
      fs::remove_all(stage, ec);
      lock.reset();
      removeCreatedFolders(created);
      return kExitBadInput;
    } catch (const std::exception& e) {
      output_error = std::string("render: ") + e.what();
    }
  }
  // Into place: the earlier run's files go, the staged ones replace them.
  removeStaleOutputs(out_dir);
  {
    const std::string move_error = moveIntoPlace(stage, out_dir, written);
    if (!move_error.empty()) output_error += (output_error.empty() ? "" : "; ") + move_error;
    std::error_code ec;
    fs::remove_all(stage, ec);
  }
  const std::string sim_error = !run.completed() ? run.failure() : eval_error;
  if (runner->interrupted() || g_stop_signal != 0) {
    summary["status"] = "interrupted";
    summary["error"] = !run.completed() ? run.failure()
                                         : std::string("interrupted by ") + (g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                               " while writing the outputs";
    std::cerr << info.name << ": " << summary["error"].get<std::string>() << "\n";
    code = 128 + (g_stop_signal ? g_stop_signal : SIGTERM);
  } else if (!sim_error.empty()) {
    summary["status"] = "simulation_failed";
    summary["error"] = sim_error;
    std::cerr << info.name << ": error: " << sim_error << "\n";
    code = kExitSimulationFailed;
  } else if (!output_error.empty()) {
    summary["status"] = "output_failed";
    summary["error"] = output_error;
  } else {
    // A check the defaults evaluate but this run had to skip leaves the run unverified, like a failure.
    summary["status"] = report.failed() > 0 || report.requiredSkipped() > 0 ? "checks_failed" : "ok";
  }
  if (!output_error.empty()) {
    summary["output_error"] = output_error;
    std::cerr << info.name << ": error while writing outputs: " << output_error << "\n";
    if (summary["status"] != "interrupted") code = kExitOutputFailed;
  }
  written.insert(written.begin(), "summary.json");
  summary["outputs"] = written;
  timing["render_setup_s"] = render_timing.setup_s;
  timing["video_draw_s"] = render_timing.video_draw_s;
  timing["video_encode_wait_s"] = render_timing.video_encode_wait_s;
  timing["video_frames"] = render_timing.video_frames;
  timing["final_png_s"] = render_timing.final_png_s;
  timing["plots_s"] = render_timing.plots_s;
  timing["total_s"] = since(started);  // the process until summary.json, start-up included
  summary["timing"] = timing;
  // The run's page (report.html) is drawn from summary.json and the files beside it, so it is
  // written last; listed in the outputs beforehand, and taken out again if it cannot be written.
  const bool page = o.render != "none";
  if (page) summary["outputs"].push_back("report.html");
  auto writeSummary = [&] {
    // Strings from outside (a model path, a --set text) may hold bytes that are not UTF-8: written
    // with U+FFFD in their place, so that summary.json is always valid JSON.
    writeTextAtomically(out_dir / "summary.json",
                        summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  };
  try {
    writeSummary();
  } catch (const std::exception& e) {
    std::cerr << info.name << ": error while writing outputs: " << e.what() << "\n";
    return kExitOutputFailed;
  }
  if (page) {
    try {
      report::writeScenarioReport(out_dir);
    } catch (const std::exception& e) {
      std::cerr << info.name << ": error while writing outputs: " << e.what() << "\n";
      summary["outputs"].erase(summary["outputs"].size() - 1);
      if (summary["status"] != "interrupted" && summary["status"] != "simulation_failed") {
        summary["status"] = "output_failed";
        summary["error"] = e.what();
      }
      summary["output_error"] = e.what();
      try {
        writeSummary();
      } catch (const std::exception&) {
      }
      if (code == kExitOk) code = kExitOutputFailed;
    }
  }

  if (!o.quiet) {
    for (const auto& c : report.checks()) {
      if (c.skippedCheck()) {
        std::cout << "  [" << (c.required ? "SKIP" : "n/a ") << "] " << c.name << "  " << c.reason << "\n";
      } else {
        std::cout << "  [" << (c.passed() ? "pass" : "FAIL") << "] " << c.name << "  err " << fmt("%.3g", c.error())
                  << (c.passed() ? " <= tol " : " > tol ") << fmt("%.3g", c.tol) << "\n";
      }
    }
    for (const auto& n : report.notes()) std::cout << "  note: " << n << "\n";
    std::cout << info.name << ": " << report.passed() << " passed, " << report.failed() << " failed, "
              << report.skipped() << " skipped; wrote " << out_dir.string() << "/ (" << fmt("%.2f", runner->wallSeconds())
              << " s of simulation)\n";
  }
  if (code == kExitOk && o.check && (report.failed() > 0 || report.requiredSkipped() > 0)) {
    if (report.requiredSkipped() > 0) {
      std::cerr << info.name << ": " << report.requiredSkipped()
                << " check(s) that the default settings evaluate were skipped (see summary.json)\n";
    }
    code = kExitCheckFailed;
  }
  return code;
}

}  // namespace robosim::app
