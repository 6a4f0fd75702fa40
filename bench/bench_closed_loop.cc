// Benchmark: the cost of closing the loop, for every registered controller on the model of its
// own scenario, and of encoding video.
//   1. Per controller and integrator: steps/s of bare mj_step (replaying the closed loop's
//      torques open loop, so the robot moves the same way) against the closed loop (continuous
//      control: RK4 evaluates the controller at all four stages); ns per compute() alone and per
//      observation (the controller model's terms at a state); compute() against the model's
//      Euler mj_step (target: <= 15 %).
//   2. frames/s of offscreen rendering alone vs rendering + in-process H.264 encoding.
//   3. a scenario's frames as its run draws them (robot, floor, path, trace, HUD): ms a frame of
//      rollout.mp4 at 1280 x 720, --quality final drawn in one pass (as before the layers) and as
//      layers (render/frame_layers.h), and draft (render::renderRun's own timing).
// Usage: build/bench/bench_closed_loop [--quick] [--steps-only | --costs-only | --video-only | --frames-only]
//        [--controller NAME]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "controllers/registry.h"
#include "core/model_terms.h"
#include "render/mp4_writer.h"
#include "render/run_renderer.h"
#include "render/scene_renderer.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace robosim;
using Eigen::VectorXd;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string cpuName() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

// Seconds of the fastest of `reps` runs of f().
template <class F>
double best(F&& f, int reps) {
  double b = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    b = std::min(b, seconds(t0, Clock::now()));
  }
  return b;
}

struct Row {
  double bare_sps = 0, closed_sps = 0;
};

constexpr long kEpisode = 2000;  // steps of one episode, restarted from the entry's start state

Row closedVsBare(const controllers::ControllerFactory& f, sim::Integrator integ, long steps, int reps) {
  const controllers::ControllerExample e = f.example();
  auto plant = sim::loadModel(e.model);
  sim::ModelPtr cm;
  if (!e.controller_model.empty()) cm = sim::loadModel(e.controller_model);
  auto controller = controllers::makeController(f.name, e.task, e.set);
  sim::SimulationOptions o;
  o.integrator = integ;
  o.actuated_joints = e.actuated;
  sim::Simulation s(plant.get(), cm.get(), *controller, o);
  const VectorXd q0 = Eigen::Map<const VectorXd>(e.q0.data(), e.q0.size());
  const VectorXd qd0 = VectorXd::Zero(plant->nv);
  std::vector<VectorXd> torques;
  s.setHook([&](const sim::Sample& x) { torques.push_back(x.command.value); });
  s.startTrial(q0, qd0);
  for (long k = 0; k < kEpisode; ++k) s.step();
  s.endTrial();
  s.setHook(nullptr);
  auto closed_loop = [&] {
    for (long k = 0; k < steps; ++k) {
      if (k % kEpisode == 0) {
        if (k) s.endTrial();
        s.startTrial(q0, qd0);
      }
      s.step();
    }
    s.endTrial();
  };
  // Bare: MuJoCo's own mj_step with the recorded torques as generalized forces.
  sim::DataPtr d(mj_makeData(plant.get()));
  plant->opt.integrator = integ == sim::Integrator::kRK4 ? mjINT_RK4 : mjINT_EULER;
  auto bare_loop = [&] {
    for (long k = 0; k < steps; ++k) {
      const long i = k % kEpisode;
      if (i == 0) {
        mj_resetData(plant.get(), d.get());
        for (int j = 0; j < plant->nq; ++j) d->qpos[j] = q0[j];
      }
      for (int j = 0; j < plant->nv; ++j) d->qfrc_applied[j] = torques[i][j];
      mj_step(plant.get(), d.get());
    }
  };
  // Interleaved repetitions, best of each, so drifting machine load hits both alike.
  Row r;
  for (int k = 0; k < reps; ++k) {
    r.bare_sps = std::max(r.bare_sps, steps / best(bare_loop, 1));
    r.closed_sps = std::max(r.closed_sps, steps / best(closed_loop, 1));
  }
  return r;
}

struct EvalCost {
  double compute_ns = 0, observe_ns = 0, mj_step_euler_ns = 0;
};

// compute() alone at a state of the example, the observation (controller-model terms) alone,
// and one Euler mj_step of the plant.
EvalCost evaluationCost(const controllers::ControllerFactory& f, int reps) {
  const controllers::ControllerExample e = f.example();
  auto plant = sim::loadModel(e.model);
  sim::ModelPtr cm;
  if (!e.controller_model.empty()) cm = sim::loadModel(e.controller_model);
  const mjModel* model = cm ? cm.get() : plant.get();
  auto c = controllers::makeController(f.name, e.task, e.set);
  sim::SimulationOptions o;
  o.actuated_joints = e.actuated;
  sim::Simulation s(plant.get(), cm.get(), *c, o);  // configures c and gives the actuated mask
  core::ModelTerms terms(model, c->request().frames);
  terms.setActuated(s.actuated());
  core::Observation obs;
  obs.q = Eigen::Map<const VectorXd>(e.q0.data(), e.q0.size());
  obs.qd = VectorXd::Constant(plant->nv, 0.3);
  obs.t = 0.4;
  obs.model = &terms;
  core::ControllerOutput out;
  out.command.value.setZero(plant->nv);
  out.state_dot.setZero(static_cast<Eigen::Index>(c->state().size()));
  out.signals.setZero(static_cast<Eigen::Index>(c->signals().size()));
  const VectorXd x = VectorXd::Constant(out.state_dot.size(), 0.1);
  terms.evaluate(obs.q.data(), obs.qd.data());
  const long n = 200000;
  EvalCost cost;
  cost.compute_ns = 1e9 * best([&] { for (long k = 0; k < n; ++k) c->compute(obs, x, out); }, reps) / n;
  // The observation as the simulation builds it: read from the plant's data when the controller
  // model is the plant's own (and no Christoffel products are asked for), else evaluated on its own.
  sim::DataPtr d(mj_makeData(plant.get()));
  for (int j = 0; j < plant->nq; ++j) d->qpos[j] = obs.q[j];
  for (int j = 0; j < plant->nv; ++j) d->qvel[j] = obs.qd[j];
  mj_forward(plant.get(), d.get());
  const bool shared = !cm && !c->request().coriolis_products;
  cost.observe_ns = 1e9 * best([&] {
    for (long k = 0; k < n / 10; ++k) {
      if (shared) terms.extract(d.get());
      else terms.evaluate(obs.q.data(), obs.qd.data());
    }
  }, reps) / (n / 10);
  plant->opt.integrator = mjINT_EULER;
  cost.mj_step_euler_ns = 1e9 * best([&] {
    for (long k = 0; k < n / 10; ++k) mj_step(plant.get(), d.get());
  }, reps) / (n / 10);
  return cost;
}

// ms a frame of a scenario's rollout.mp4 (its default run, the first duration_s seconds of it), as
// renderRun draws it; the best of `reps`.
double scenarioFrameMs(const std::string& name, double duration_s, bool draft, bool layered, int reps) {
  const scenarios::ScenarioEntry& entry = scenarios::findScenario(name);
  const auto probe = entry.make();
  const scenarios::ScenarioInfo info = probe->info();
  scenarios::Runner runner(entry.make, scenarios::makeParamSet(*probe), std::min(duration_s, info.duration_s), info.dt_s);
  runner.prepare();
  runner.simulate();
  const std::string dir = "/tmp/robosim_bench_frames";
  std::filesystem::create_directories(dir);
  double best = INFINITY;
  for (int k = 0; k < reps; ++k) {
    render::RenderTiming timing;
    render::RunRenderOptions o;
    o.png = false;
    o.mp4 = true;
    o.draft = draft;
    o.layered = layered;
    o.time_scale = info.video_time_scale;
    o.timing = &timing;
    std::vector<std::string> written;
    render::renderRun(runner.run(), runner.visuals(), name, o, dir, written);
    best = std::min(best, 1000 * timing.video_draw_s / std::max(1L, timing.video_frames));
  }
  std::filesystem::remove_all(dir);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, steps_only = false, video_only = false, costs_only = false, frames_only = false;
  std::string only;  // --controller NAME: that controller alone
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf(
          "usage: bench_closed_loop [--quick] [--steps-only | --costs-only | --video-only | --frames-only]\n"
          "                         [--controller NAME]\n"
          "Closed loop against bare mj_step for every registered controller (Euler, RK4), the cost of one\n"
          "compute() and one observation, render / render + MP4 frame rates, and the cost of a frame of four\n"
          "scenarios' videos (final quality in one pass and as layers, draft). Takes about 4 minutes; run it\n"
          "on an otherwise idle machine from the repository root (the models are read from models/).\n");
      return 0;
    }
    if (std::strcmp(argv[i], "--controller") == 0 && i + 1 < argc) only = argv[++i];
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    steps_only = steps_only || std::strcmp(argv[i], "--steps-only") == 0;
    video_only = video_only || std::strcmp(argv[i], "--video-only") == 0;
    costs_only = costs_only || std::strcmp(argv[i], "--costs-only") == 0;
    frames_only = frames_only || std::strcmp(argv[i], "--frames-only") == 0;
  }
  const long steps = quick ? 20000 : 200000;
  const int reps = quick ? 2 : 5;
  std::printf("machine: %s, %u hardware threads\n\n", cpuName().c_str(), std::thread::hardware_concurrency());

  if (frames_only || (!steps_only && !costs_only)) {
    // A scenario's frames: what a run's video costs, overlays and HUD included.
    // One pass: every frame drawn whole (as before render/frame_layers.h); layered: as the runs draw them.
    std::printf("%-22s %18s %18s %18s\n", "ms a frame (1280x720)", "final, one pass", "final, layered", "draft, layered");
    for (const char* name : {"rp_task_frame_fl", "planar2r_circle", "polar2r_adaptive", "mass_pulley_pid"}) {
      const double d = quick ? 1.0 : 3.0;
      const int reps = quick ? 1 : 3;
      const double one_pass = scenarioFrameMs(name, d, false, false, reps);
      const double layered = scenarioFrameMs(name, d, false, true, reps);
      std::printf("%-22s %18.1f %18.1f %18.1f\n", name, one_pass, layered, scenarioFrameMs(name, d, true, true, reps));
    }
    std::printf("\n");
    if (frames_only) return 0;
  }
  if (!video_only) {
    if (!costs_only) std::printf("%-26s %-28s %-6s %12s %12s %7s\n", "controller", "model", "integr", "bare st/s", "closed st/s", "ratio");
    for (const auto& e : controllers::controllerRegistry()) {
      if (costs_only) break;
      if (!only.empty() && e.name != only) continue;
      for (auto integ : {sim::Integrator::kEuler, sim::Integrator::kRK4}) {
        const Row r = closedVsBare(e, integ, steps, reps);
        std::printf("%-26s %-28s %-6s %12.0f %12.0f %6.2fx\n", e.name.c_str(), e.example().model.c_str(),
                    integ == sim::Integrator::kRK4 ? "RK4" : "Euler", r.bare_sps, r.closed_sps, r.bare_sps / r.closed_sps);
      }
    }
    std::printf("\n%-26s %12s %14s %16s %18s\n", "controller", "compute ns", "observation ns", "mj_step ns (Eul)",
                "compute / mj_step");
    for (const auto& e : controllers::controllerRegistry()) {
      if (!only.empty() && e.name != only) continue;
      const EvalCost c = evaluationCost(e, reps);
      std::printf("%-26s %12.0f %14.0f %16.0f %17.1f%%\n", e.name.c_str(), c.compute_ns, c.observe_ns,
                  c.mj_step_euler_ns, 100 * c.compute_ns / c.mj_step_euler_ns);
    }
  }

  if (steps_only || costs_only) return 0;
  auto m = sim::loadModel("models/rp_planar.xml");
  const int width = 1280, height = 720, frames = quick ? 20 : 90;
  std::vector<unsigned char> rgb;
  double q[2] = {0, 2};
  auto renderAll = [&](render::SceneRenderer& r, render::Mp4Writer* video) {
    const auto t0 = Clock::now();
    for (int k = 0; k < frames; ++k) {
      q[0] = 0.02 * k;
      r.render(q, std::vector<render::Polyline>{}, "t", "0", "bench", rgb);
      if (video) video->addFrame(rgb);
    }
    if (video) video->finalize();
    return frames / seconds(t0, Clock::now());
  };
  // The frame as it was drawn before (multisampled, with the skybox the floor hides), as it is drawn
  // now (--quality final: the skybox left out where the floor fills the view), and as a draft.
  struct Way {
    const char* name;
    int samples;
    bool skybox;
  };
  double final_fps = 0;
  for (const Way& w : {Way{"multisampled, skybox drawn (before)", -1, true}, Way{"--quality final", -1, false},
                       Way{"--quality draft", 0, false}}) {
    render::SceneRenderer r(m.get(), width, height, w.samples);
    r.frame({Eigen::Vector3d(2, 3, 0), Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d::Zero()}, true);
    if (w.skybox) r.setSkybox(true);
    renderAll(r, nullptr);  // warm-up
    double fps = 0;
    for (int k = 0; k < (quick ? 1 : 3); ++k) fps = std::max(fps, renderAll(r, nullptr));
    std::printf("\n%dx%d, %s: %.1f ms a frame (%.1f frames/s)", width, height, w.name, 1000 / fps, fps);
    if (!w.skybox && w.samples < 0) final_fps = fps;
  }
  render::SceneRenderer r(m.get(), width, height);
  r.frame({Eigen::Vector3d(2, 3, 0), Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d::Zero()}, true);
  double with_video = 0;
  for (int k = 0; k < (quick ? 1 : 3); ++k) {
    render::Mp4Writer video("/tmp/robosim_bench.mp4", width, height, 30);
    with_video = std::max(with_video, renderAll(r, &video));
  }
  std::printf("\n%dx%d: render only %.1f frames/s, render + MP4 %.1f frames/s, ratio %.2f\n", width, height,
              final_fps, with_video, with_video / final_fps);
  return 0;
}
