// Benchmark: cost of closing the loop and of encoding video.
//   1. steps/s of bare mj_step on the RP model vs the closed loop with task_frame_fl
//      (continuous control, so RK4 evaluates the controller at all four stages), for
//      Euler and RK4, and their ratio (target: closed loop <= 1.15x bare).
//   2. frames/s of offscreen rendering alone vs rendering + in-process H.264 encoding
//      (target: >= 0.9x the render-only rate).
// Usage: build/bench/bench_closed_loop [--quick] [--steps-only | --video-only]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "controllers/registry.h"
#include "render/mp4_writer.h"
#include "render/scene_renderer.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"
#include "sim/trajectory.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace robosim;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string cpuName() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

// Best of `reps` timings of `steps` steps, as steps per second.
template <class F>
double stepsPerSecond(F&& step, long steps, int reps) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    step(steps);
    best = std::min(best, seconds(t0, Clock::now()));
  }
  return steps / best;
}

std::unique_ptr<controllers::Controller> makeTaskFrameFL() {
  controllers::ControllerConfig c;
  c.values["task_axes"] = {0, 1};
  c.values["R"] = {-0.8, 0.6, -0.6, -0.8};
  c.values["kp"] = {4, 16};
  c.values["kd"] = {4, 8};
  auto law = std::make_shared<sim::BangCoastBang>(5, 3, 2);
  c.reference = std::make_shared<sim::LinearPath>(Eigen::Vector2d(2, 3), Eigen::Vector2d(-2, 0), law);
  return controllers::makeController("task_frame_fl", c);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, steps_only = false, video_only = false;
  for (int i = 1; i < argc; ++i) {
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    steps_only = steps_only || std::strcmp(argv[i], "--steps-only") == 0;
    video_only = video_only || std::strcmp(argv[i], "--video-only") == 0;
  }
  const long steps = quick ? 20000 : 200000;
  const int reps = quick ? 2 : 7;
  std::printf("machine: %s, %u hardware threads\n\n", cpuName().c_str(), std::thread::hardware_concurrency());

  auto m = sim::loadModel("models/rp_planar.xml");
  // mjcb_control is installed by the first Simulation; the bare loop then only pays its
  // (no-op) dispatch, as any program using robosim would.
  if (!video_only) std::printf("%-8s %16s %20s %8s\n", "integr.", "bare steps/s", "closed-loop steps/s", "ratio");
  for (auto integ : {sim::Integrator::kEuler, sim::Integrator::kRK4}) {
    if (video_only) break;
    // The closed loop: one 2 s episode of the exercise (2000 steps), restarted from the
    // initial state until `steps` steps are done.
    auto controller = makeTaskFrameFL();
    sim::SimulationOptions o;
    o.integrator = integ;
    sim::Simulation s(m.get(), nullptr, "ee", *controller, o);
    std::vector<Eigen::Vector2d> torques;
    s.setStepHook([&](const mjModel*, const mjData*, const controllers::Command& c) { torques.push_back(c.value); });
    s.reset(Eigen::Vector2d(0, 2), Eigen::Vector2d::Zero());
    for (int k = 0; k < 2000; ++k) s.step();
    s.setStepHook(nullptr);
    auto closed_loop = [&](long n) {
      for (long k = 0; k < n; ++k) {
        if (k % 2000 == 0) s.reset(Eigen::Vector2d(0, 2), Eigen::Vector2d::Zero());
        s.step();
      }
    };
    // Bare: the same motion by replaying the recorded torques open loop (a robot at rest
    // steps faster than a moving one, so the baseline must move the same way).
    sim::DataPtr d(mj_makeData(m.get()));
    auto bare_loop = [&](long n) {
      for (long k = 0; k < n; ++k) {
        const long i = k % 2000;
        if (i == 0) {
          mj_resetData(m.get(), d.get());
          d->qpos[1] = 2;
        }
        d->qfrc_applied[0] = torques[i][0];
        d->qfrc_applied[1] = torques[i][1];
        mj_step(m.get(), d.get());
      }
    };
    // Interleaved repetitions, best of each, so drifting machine load hits both alike.
    double bare = 0, closed = 0;
    for (int r = 0; r < reps; ++r) {
      bare = std::max(bare, stepsPerSecond(bare_loop, steps, 1));
      closed = std::max(closed, stepsPerSecond(closed_loop, steps, 1));
    }
    std::printf("%-8s %16.0f %20.0f %7.2fx\n", integ == sim::Integrator::kRK4 ? "RK4" : "Euler", bare, closed,
                bare / closed);
  }

  if (steps_only) return 0;
  const int width = 1280, height = 720, frames = quick ? 20 : 90;
  render::SceneRenderer r(m.get(), width, height);
  r.frame({Eigen::Vector3d(2, 3, 0), Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d::Zero()}, true);
  std::vector<unsigned char> rgb;
  double q[2] = {0, 2};
  auto renderAll = [&](render::Mp4Writer* video) {
    const auto t0 = Clock::now();
    for (int k = 0; k < frames; ++k) {
      q[0] = 0.02 * k;
      r.render(q, {}, "t", "0", "bench", rgb);
      if (video) video->addFrame(rgb);
    }
    if (video) video->finalize();
    return frames / seconds(t0, Clock::now());
  };
  renderAll(nullptr);  // warm-up
  // Interleaved repetitions, best of each (the machine's load drifts between runs).
  double render_only = 0, with_video = 0;
  for (int r = 0; r < (quick ? 1 : 3); ++r) {
    render_only = std::max(render_only, renderAll(nullptr));
    render::Mp4Writer video("/tmp/robosim_bench.mp4", width, height, 30);
    with_video = std::max(with_video, renderAll(&video));
  }
  std::printf("\n%dx%d: render only %.1f frames/s, render + MP4 %.1f frames/s, ratio %.2f\n", width, height,
              render_only, with_video, with_video / render_only);
  return 0;
}
