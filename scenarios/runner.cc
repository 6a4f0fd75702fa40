#include "scenarios/runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "render/line_plot.h"
#include "render/mp4_writer.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "sim/simulation.h"

namespace robosim::scenarios {

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string out;
  std::vector<std::string> sets;
  std::string config;
  bool list_params = false;
  double duration_s = NAN;
  double dt_s = NAN;
  std::string render = "png";
  int width = 1280, height = 720, fps = 30;
  bool check = false;
  bool quiet = false;
};

bool wantsPng(const std::string& r) { return r == "png" || r == "all"; }
bool wantsMp4(const std::string& r) { return r == "mp4" || r == "all"; }

void validateOptions(const Options& o, RunSettings& s, const Scenario& sc) {
  s.duration_s = std::isnan(o.duration_s) ? sc.defaultDuration() : o.duration_s;
  s.dt_s = std::isnan(o.dt_s) ? sc.defaultDt() : o.dt_s;
  s.quiet = o.quiet;
  auto bad = [](const std::string& what) { throw ParamError(what); };
  if (!std::isfinite(s.duration_s) || !(s.duration_s > 0)) bad("--duration must be a finite number > 0 s");
  if (!std::isfinite(s.dt_s) || !(s.dt_s > 0)) bad("--dt must be a finite number > 0 s, got " + std::to_string(s.dt_s));
  if (s.dt_s > s.duration_s) bad("--dt (" + std::to_string(s.dt_s) + " s) exceeds --duration (" + std::to_string(s.duration_s) + " s)");
  if (s.duration_s / s.dt_s > 5e7) bad("--duration / --dt exceeds 5e7 steps");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320) bad("--width and --height must be within 16..7680 x 16..4320");
  if (o.width % 2 || o.height % 2) bad("--width and --height must be even (H.264 yuv420p video)");
  if (o.fps < 1 || o.fps > 240) bad("--fps must be within 1..240");
}

// Creates the output folder and proves it writable, before anything is computed.
void prepareOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw ParamError("cannot create output folder '" + dir + "': " + (ec ? ec.message() : "not a directory"));
  }
  const fs::path probe = fs::path(dir) / ".robosim-write-probe";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x") || !(f.flush())) throw ParamError("output folder '" + dir + "' is not writable");
  }
  fs::remove(probe, ec);
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + path.string());
  }
  fs::rename(tmp, path);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

// Everything drawn: final.png and rollout.mp4 from the log's rows, plots from its columns.
class OutputRenderer {
 public:
  OutputRenderer(const Scenario& sc, const Visuals& v, const Options& o, const fs::path& dir)
      : sc_(sc), v_(v), o_(o), dir_(dir), log_(sc.log()) {
    for (const auto& c : sc.qColumns()) q_cols_.push_back(log_.column(c));
    for (int i = 0; i < 3; ++i) {
      trace_cols_[i] = v.trace_columns[i].empty() ? -1 : static_cast<long>(log_.column(v.trace_columns[i]));
    }
    for (const auto& h : v.hud) hud_cols_.push_back(log_.column(h.second));
    t_col_ = log_.column("t");
  }

  void images(bool png, bool mp4, std::vector<std::string>& written) {
    const size_t rows = log_.rows();
    if (rows == 0) return;
    render::SceneRenderer renderer(v_.model, o_.width, o_.height);
    std::vector<Eigen::Vector3d> framing = v_.frame_points;
    for (size_t r = 0; r < rows; r += std::max<size_t>(1, rows / 400)) framing.push_back(tracePoint(r));
    framing.push_back(tracePoint(rows - 1));
    renderer.frame(framing, v_.top_down);
    std::vector<unsigned char> rgb;
    if (mp4) {
      const double t_end = log_.at(rows - 1, t_col_);
      const long frames = std::max(1L, std::lround(std::floor(t_end * o_.fps + 1e-9)));
      render::Mp4Writer video((dir_ / "rollout.mp4").string(), o_.width, o_.height, o_.fps);
      size_t row = 0;
      for (long k = 0; k < frames; ++k) {
        const double t = static_cast<double>(k) / o_.fps;
        while (row + 1 < rows && log_.at(row + 1, t_col_) <= t + 1e-9) ++row;
        draw(renderer, row, rgb);
        video.addFrame(rgb);
      }
      video.finalize();
      written.push_back("rollout.mp4");
    }
    if (png) {
      draw(renderer, rows - 1, rgb);
      render::writePng((dir_ / "final.png").string(), rgb, o_.width, o_.height);
      written.push_back("final.png");
    }
  }

  void plots(std::vector<std::string>& written) {
    if (log_.rows() < 2) return;
    fs::create_directories(dir_ / "plots");
    const std::vector<double> t = log_.series("t");
    for (const auto& p : v_.plots) {
      render::PlotSpec spec;
      spec.title = p.title;
      spec.xlabel = "t [s]";
      spec.ylabel = p.ylabel;
      for (const auto& s : p.series) spec.series.push_back({s.label, t, log_.series(s.column), s.dashed, s.colour});
      render::writeLinePlot((dir_ / "plots" / p.file).string(), spec);
      written.push_back("plots/" + p.file);
    }
  }

 private:
  Eigen::Vector3d tracePoint(size_t r) const {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      if (trace_cols_[i] >= 0) p[i] = log_.at(r, static_cast<size_t>(trace_cols_[i]));
    }
    return p;
  }

  void draw(render::SceneRenderer& renderer, size_t row, std::vector<unsigned char>& rgb) {
    qpos_.resize(q_cols_.size());
    for (size_t i = 0; i < q_cols_.size(); ++i) qpos_[i] = log_.at(row, q_cols_[i]);
    std::vector<render::Polyline> lines = v_.static_lines;
    render::Polyline trace;
    trace.rgba = v_.trace_rgba;
    trace.width_m = 0.025;
    for (size_t r = 0; r <= row; ++r) trace.points_W.push_back(tracePoint(r));
    lines.push_back(std::move(trace));
    std::string labels = "t", values = fmt("%.3f s", log_.at(row, t_col_));
    for (size_t i = 0; i < hud_cols_.size(); ++i) {
      labels += "\n" + v_.hud[i].first;
      values += "\n" + fmt("%+.4f", log_.at(row, hud_cols_[i]));
    }
    renderer.render(qpos_.data(), lines, labels, values, sc_.name(), rgb);
  }

  const Scenario& sc_;
  const Visuals& v_;
  const Options& o_;
  fs::path dir_;
  const sim::Recorder& log_;
  std::vector<size_t> q_cols_, hud_cols_;
  std::array<long, 3> trace_cols_{-1, -1, -1};
  size_t t_col_ = 0;
  std::vector<double> qpos_;
};

nlohmann::json finalState(const Scenario& sc) {
  const sim::Recorder& log = sc.log();
  nlohmann::json f;
  if (log.rows() == 0) return f;
  const size_t r = log.rows() - 1;
  f["t"] = log.at(r, log.column("t"));
  f["q"] = nlohmann::json::array();
  f["qd"] = nlohmann::json::array();
  for (const auto& c : sc.qColumns()) f["q"].push_back(log.at(r, log.column(c)));
  for (const auto& c : sc.qdColumns()) f["qd"].push_back(log.at(r, log.column(c)));
  return f;
}

// Removes outputs of an earlier run that this run does not rewrite, so a folder never
// mixes two runs.
void removeStaleOutputs(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"summary.json", "log.csv", "final.png", "rollout.mp4"}) fs::remove(dir / f, ec);
  if (fs::is_directory(dir / "plots")) {
    for (const auto& e : fs::directory_iterator(dir / "plots", ec)) {
      if (e.path().extension() == ".png") fs::remove(e.path(), ec);
    }
  }
}

}  // namespace

int runScenario(Scenario& sc, int argc, char** argv) {
  Options o;
  CLI::App app(sc.description(), sc.name());
  app.add_option("--out", o.out, "output folder (default: out/" + sc.name() + ")");
  app.add_option("--set", o.sets, "override a parameter, KEY=VALUE; vectors as comma lists (--set q0=0,2); repeatable");
  app.add_option("--config", o.config, "read parameters from a YAML file (same keys); --set wins over it");
  app.add_flag("--list-params", o.list_params, "print every parameter: key, default, unit, meaning; then exit");
  app.add_option("--duration", o.duration_s, "simulated time [s] (default " + fmt("%g", sc.defaultDuration()) + ")");
  app.add_option("--dt", o.dt_s, "integration step [s] (default " + fmt("%g", sc.defaultDt()) + ")");
  app.add_option("--render", o.render, "none | png (final.png + plots/*.png) | mp4 (rollout.mp4) | all")->capture_default_str()
      ->check(CLI::IsMember({"none", "png", "mp4", "all"}));
  app.add_option("--width", o.width, "image width [px], even")->capture_default_str();
  app.add_option("--height", o.height, "image height [px], even")->capture_default_str();
  app.add_option("--fps", o.fps, "video frame rate [1/s]")->capture_default_str();
  app.add_flag("--check", o.check, "exit 1 if any check fails");
  app.add_flag("--quiet", o.quiet, "no progress output");
  app.footer(
      "Outputs in the folder: summary.json, log.csv, final.png, plots/*.png, rollout.mp4.\n"
      "Exit codes: 0 ok, 1 a check failed (with --check), 2 bad input (usage, parameter, model file),\n"
      "3 simulation failure (divergence, singularity the controller cannot handle).\n"
      "Parameters: see --list-params.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << sc.name() << ": " << e.what() << "\nRun with --help for usage.\n";
    return kExitBadInput;
  }

  ParamSet params(sc.params());
  if (o.list_params) {
    params.print(std::cout);
    return kExitOk;
  }

  RunSettings settings;
  const fs::path out_dir = o.out.empty() ? fs::path("out") / sc.name() : fs::path(o.out);
  try {
    validateOptions(o, settings, sc);
    if (!o.config.empty()) params.loadYaml(o.config);
    for (const auto& s : o.sets) params.setAssignment(s);
    sc.setup(params, settings);
    prepareOutDir(out_dir.string());
  } catch (const std::exception& e) {
    std::cerr << sc.name() << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }

  if (!settings.quiet) {
    std::cout << sc.name() << ": simulating " << settings.duration_s << " s at dt = " << settings.dt_s << " s\n";
  }
  std::string sim_error;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    sc.simulate(settings);
  } catch (const sim::SimulationError& e) {
    sim_error = e.what();
  } catch (const std::exception& e) {
    sim_error = std::string("simulation failed: ") + e.what();
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  int code = kExitOk;
  try {
    removeStaleOutputs(out_dir);
    nlohmann::json summary;
    summary["scenario"] = sc.name();
    summary["model"] = sc.modelPath();
    summary["controller"] = sc.controllerName();
    summary["params"] = params.toJson();
    summary["dt"] = settings.dt_s;
    summary["duration"] = settings.duration_s;
    summary["steps"] = sc.log().rows() ? static_cast<long>(sc.log().rows()) - 1 : 0;
    summary["wall_s"] = wall_s;
    summary["final"] = finalState(sc);
    summary["values"] = nlohmann::json::object();
    summary["checks"] = nlohmann::json::array();
    std::vector<Check> checks;
    if (sim_error.empty()) {
      sc.evaluate(summary["values"], checks);
      for (const auto& c : checks) summary["checks"].push_back(c.toJson());
      summary["status"] = "ok";
    } else {
      summary["status"] = "simulation_failed";
      summary["error"] = sim_error;
      std::cerr << sc.name() << ": error: " << sim_error << "\n";
      code = kExitSimulationFailed;
    }

    sc.log().writeCsv((out_dir / "log.csv").string());
    std::vector<std::string> written{"summary.json", "log.csv"};
    if (o.render != "none") {
      const Visuals visuals = sc.visuals();
      OutputRenderer renderer(sc, visuals, o, out_dir);
      try {
        renderer.images(wantsPng(o.render), wantsMp4(o.render), written);
        if (wantsPng(o.render)) renderer.plots(written);
      } catch (const std::exception& e) {
        // Rendering problems must not lose the numbers: report them in the summary.
        summary["render_error"] = e.what();
        std::cerr << sc.name() << ": render error: " << e.what() << "\n";
        if (code == kExitOk) code = kExitSimulationFailed;
      }
    }
    summary["outputs"] = written;
    writeTextAtomically(out_dir / "summary.json", summary.dump(2) + "\n");

    int failed = 0;
    for (const auto& c : checks) failed += c.pass ? 0 : 1;
    if (!settings.quiet) {
      for (const auto& c : checks) {
        std::cout << "  [" << (c.pass ? "pass" : "FAIL") << "] " << c.name << "  err " << fmt("%.3g", c.error())
                  << " <= tol " << fmt("%.3g", c.tol) << "\n";
      }
      std::cout << sc.name() << ": " << (checks.size() - failed) << "/" << checks.size() << " checks passed; wrote "
                << out_dir.string() << "/ in " << fmt("%.2f", wall_s) << " s of simulation\n";
    }
    if (failed && code == kExitOk && o.check) code = kExitCheckFailed;
  } catch (const std::exception& e) {
    std::cerr << sc.name() << ": error while writing outputs: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  return code;
}

}  // namespace robosim::scenarios
