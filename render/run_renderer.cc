#include "render/run_renderer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "render/mp4_writer.h"
#include "render/png_writer.h"
#include "render/run_plots.h"
#include "render/scene_renderer.h"

namespace robosim::render {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

View viewOf(scenarios::View v) {
  switch (v) {
    case scenarios::View::kTopDown: return View::kTopDown;
    case scenarios::View::kFront: return View::kFront;
    case scenarios::View::kObliqueLeft: return View::kObliqueLeft;
    default: return View::kOblique;
  }
}

class Frames {
 public:
  Frames(const scenarios::Run& run, const scenarios::Visuals& v, const std::string& caption, const RunRenderOptions& o)
      : run_(run), v_(v), caption_(caption), log_(run.log()), renderer_(run.plant(), o.width, o.height, o.draft ? 0 : -1) {
    renderer_.setLayered(o.layered);
    for (const auto& c : run.qColumns()) q_cols_.push_back(log_.column(c));
    if (!v.trace.empty()) {
      for (const char* a : {"_x", "_y", "_z"}) trace_cols_.push_back(log_.column(v.trace + a));
    }
    for (int i = 0; i < 3; ++i) marker_cols_[i] = v.marker_columns[i].empty() ? -1 : long(log_.column(v.marker_columns[i]));
    for (const auto& h : v.hud) hud_cols_.push_back(log_.column(h.column));
    for (const auto& s : v.segments) {
      std::array<long, 6> c;
      for (int i = 0; i < 3; ++i) {
        c[i] = s.origin[i].empty() ? -1 : long(log_.column(s.origin[i]));
        c[3 + i] = s.direction[i].empty() ? -1 : long(log_.column(s.direction[i]));
      }
      segment_cols_.push_back(c);
    }
    for (const auto& l : v.lines) lines_.push_back({l.points_W, l.rgba, l.width_m});
    std::vector<Eigen::Vector3d> framing = v.frame_points;
    const size_t rows = log_.rows();
    std::vector<std::string> framed = v.keep_in_view;
    if (!v.trace.empty()) framed.push_back(v.trace);
    for (const std::string& f : framed) {
      const size_t cx = log_.column(f + "_x"), cy = log_.column(f + "_y"), cz = log_.column(f + "_z");
      for (size_t r = 0; r < rows; r += std::max<size_t>(1, rows / 400)) {
        framing.emplace_back(log_.at(r, cx), log_.at(r, cy), log_.at(r, cz));
      }
      framing.emplace_back(log_.at(rows - 1, cx), log_.at(rows - 1, cy), log_.at(rows - 1, cz));
    }
    // Every geom over the whole run (its bounding sphere's box, at up to 200 rows and the last):
    // the robot stays whole in view (a prismatic link's tail included), not only its traced points.
    std::vector<std::pair<Eigen::Vector3d, double>> spheres;
    for (size_t r = 0; r < rows; r += std::max<size_t>(1, rows / 200)) geomSpheresAt(r, spheres);
    geomSpheresAt(rows - 1, spheres);
    for (const auto& [c, radius] : spheres) {
      for (int i = 0; i < 3; ++i) {
        framing.push_back(c + radius * Eigen::Vector3d::Unit(i));
        framing.push_back(c - radius * Eigen::Vector3d::Unit(i));
      }
    }
    renderer_.frame(framing, viewOf(v.view), v.azimuth_deg);
    double thinnest = v.trace.empty() ? INFINITY : v.trace_width_m;
    for (const auto& l : v.lines) thinnest = std::min(thinnest, l.width_m);
    for (const auto& s : v.segments) thinnest = std::min(thinnest, s.width_m);
    renderer_.fitLines(std::isfinite(thinnest) ? thinnest : 0);
  }

  // What of the frame at `row` falls outside the image (geoms, paths, the trace so far, the marker),
  // described, or "" when everything is in view.
  std::string outsideView(size_t row) {
    std::vector<std::pair<Eigen::Vector3d, double>> spheres;
    geomSpheresAt(row, spheres);
    for (size_t g = 0; g < spheres.size(); ++g) {
      if (!renderer_.inView(spheres[g].first, spheres[g].second)) return "geom " + std::to_string(g) + " of the model";
    }
    for (const auto& l : lines_) {
      for (const auto& p : l.points_W) {
        if (!renderer_.inView(p, renderer_.lineRadius(l.width_m))) return "a point of a drawn path";
      }
    }
    if (!trace_cols_.empty()) {
      for (size_t r = run_.rowsOf(scenarios::Row(log_, row).trial()).first; r <= row; ++r) {
        if (!renderer_.inView(tracePoint(r), renderer_.lineRadius(v_.trace_width_m))) return "a point of the trace";
      }
    }
    return "";
  }

  // The frame at a logged row: robot, lines, the trace of its trial so far, the marker, the HUD.
  void draw(size_t row, std::vector<unsigned char>& rgb) {
    qpos_.resize(q_cols_.size());
    for (size_t i = 0; i < q_cols_.size(); ++i) qpos_[i] = log_.at(row, q_cols_[i]);
    std::vector<Polyline> lines = lines_;
    const int trial = scenarios::Row(log_, row).trial();
    if (!trace_cols_.empty()) {
      Polyline trace;
      trace.rgba = {0.85f, 0.1f, 0.1f, 1.0f};
      trace.width_m = v_.trace_width_m;
      size_t from = run_.rowsOf(trial).first;
      if (v_.trace_window_s > 0) {
        const size_t t_col = log_.column("t");
        while (from < row && log_.at(from, t_col) < log_.at(row, t_col) - v_.trace_window_s) ++from;
      }
      for (size_t r = from; r <= row; ++r) trace.points_W.push_back(tracePoint(r));
      lines.push_back(std::move(trace));
    }
    for (size_t k = 0; k < segment_cols_.size(); ++k) {
      const auto& c = segment_cols_[k];
      const auto& s = v_.segments[k];
      Eigen::Vector3d o, d;
      for (int i = 0; i < 3; ++i) {
        o[i] = c[i] >= 0 ? log_.at(row, c[i]) : 0.0;
        d[i] = c[3 + i] >= 0 ? log_.at(row, c[3 + i]) : 0.0;
      }
      o.z() += s.lift_m;
      lines.push_back({{o, o + s.length_m * d}, s.rgba, s.width_m});
    }
    std::vector<Marker> markers;
    if (marker_cols_[0] >= 0 || marker_cols_[1] >= 0 || marker_cols_[2] >= 0) {
      Marker m;
      m.radius_m = v_.marker_radius_m;
      for (int i = 0; i < 3; ++i) m.p_W[i] = marker_cols_[i] >= 0 ? log_.at(row, marker_cols_[i]) : 0.0;
      markers.push_back(m);
    }
    std::string labels = "t", values = fmt("%.3f s", log_.at(row, log_.column("t")));
    if (run_.trials() > 1) {
      labels += "\ntrial";
      values += "\n" + std::to_string(trial + 1) + " / " + std::to_string(run_.trials());
    }
    for (size_t i = 0; i < hud_cols_.size(); ++i) {
      labels += "\n" + v_.hud[i].label;
      values += "\n" + fmt("%+.5g", log_.at(row, hud_cols_[i]));
    }
    renderer_.render(qpos_.data(), lines, markers, labels, values, caption_, rgb);
  }
  const SceneRenderer::FrameCounts& counts() const { return renderer_.frameCounts(); }
  long pixels() const { return static_cast<long>(renderer_.width()) * renderer_.height(); }

 private:
  void geomSpheresAt(size_t row, std::vector<std::pair<Eigen::Vector3d, double>>& out) {
    qpos_.resize(q_cols_.size());
    for (size_t i = 0; i < q_cols_.size(); ++i) qpos_[i] = log_.at(row, q_cols_[i]);
    renderer_.geomSpheres(qpos_.data(), out);
  }
  Eigen::Vector3d tracePoint(size_t r) const {
    return {log_.at(r, trace_cols_[0]), log_.at(r, trace_cols_[1]), log_.at(r, trace_cols_[2])};
  }

  const scenarios::Run& run_;
  const scenarios::Visuals& v_;
  std::string caption_;
  const sim::Recorder& log_;
  SceneRenderer renderer_;
  std::vector<size_t> q_cols_, trace_cols_, hud_cols_;
  long marker_cols_[3] = {-1, -1, -1};
  std::vector<std::array<long, 6>> segment_cols_;
  std::vector<Polyline> lines_;
  std::vector<double> qpos_;
};

// Returns the number of frames written (fewer when o.stop() ended the video early).
long writeVideo(const scenarios::Run& run, Frames& frames, const RunRenderOptions& o, const std::string& path) {
  long written = 0;
  const auto t = run.series("t");
  Mp4Writer video(path, o.width, o.height, o.fps);
  std::vector<unsigned char> rgb;
  RenderTiming ignored;
  RenderTiming& timing = o.timing ? *o.timing : ignored;
  // Each trial at its own pace: frame k of a trial shows the last row at or before k / fps.
  const SceneRenderer::FrameCounts before = frames.counts();
  for (int trial = 0; trial < run.trials(); ++trial) {
    const auto [b, e] = run.rowsOf(trial);
    if (b == e) break;
    const double fps_sim = o.fps * o.time_scale;  // frames per simulated second
    const long n = videoFramesOfTrial(t[e - 1], o);
    size_t row = b;
    for (long k = 0; k < n; ++k) {
      if (o.stop && o.stop()) break;
      const double tk = static_cast<double>(k) / fps_sim;
      while (row + 1 < e && t[row + 1] <= tk + 1e-9) ++row;
      const auto t0 = Clock::now();
      frames.draw(row, rgb);
      const auto t1 = Clock::now();
      video.addFrame(rgb);
      timing.video_draw_s += seconds(t0, t1);
      timing.video_encode_wait_s += seconds(t1, Clock::now());
      ++written;
    }
    if (o.stop && o.stop()) break;
  }
  const auto t0 = Clock::now();
  video.finalize();
  timing.video_encode_wait_s += seconds(t0, Clock::now());
  timing.video_frames = written;
  const long layered = frames.counts().layered - before.layered;
  timing.video_frames_layered = layered;
  timing.video_foreground_share =
      layered > 0 ? double(frames.counts().foreground_px - before.foreground_px) / (double(layered) * frames.pixels()) : 0;
  return written;
}

}  // namespace

long videoFramesOfTrial(double duration_s, const RunRenderOptions& o) {
  return std::max(1L, std::lround(std::floor(duration_s * o.fps * o.time_scale + 1e-9)));
}

FramingReport checkFraming(const scenarios::Run& run, const scenarios::Visuals& v, const RunRenderOptions& o) {
  FramingReport report;
  if (run.empty()) return report;
  Frames frames(run, v, "", o);
  const auto t = run.series("t");
  // The video's frames, as writeVideo picks them: frame k of a trial shows the last row at or before k / fps.
  for (int trial = 0; trial < run.trials(); ++trial) {
    const auto [b, e] = run.rowsOf(trial);
    if (b == e) break;
    const double fps_sim = o.fps * o.time_scale;
    const long n = videoFramesOfTrial(t[e - 1], o);
    size_t row = b;
    for (long k = 0; k <= n; ++k) {  // and the trial's last row (final.png)
      const double tk = k < n ? static_cast<double>(k) / fps_sim : t[e - 1];
      while (row + 1 < e && t[row + 1] <= tk + 1e-9) ++row;
      ++report.frames;
      const std::string what = frames.outsideView(row);
      if (what.empty()) continue;
      if (report.outside++ == 0) {
        char at[64];
        std::snprintf(at, sizeof(at), " at t = %.3f s of trial %d", t[row], trial + 1);
        report.first = what + at;
      }
    }
  }
  return report;
}

std::vector<std::vector<unsigned char>> drawFrames(const scenarios::Run& run, const scenarios::Visuals& v,
                                                   const std::string& caption, const RunRenderOptions& o, const std::vector<size_t>& rows,
                                                   long* layered) {
  std::vector<std::vector<unsigned char>> out;
  if (run.empty()) return out;
  Frames frames(run, v, caption, o);
  for (size_t row : rows) {
    out.emplace_back();
    frames.draw(std::min(row, run.log().rows() - 1), out.back());
  }
  if (layered) *layered = frames.counts().layered;
  return out;
}

void renderRun(const scenarios::Run& run, const scenarios::Visuals& v, const std::string& caption,
               const RunRenderOptions& o, const std::string& dir, std::vector<std::string>& written) {
  if (run.empty()) return;
  const fs::path d(dir);
  // Each output on its own, so that one that cannot be written does not cost the others; the
  // errors are reported together at the end.
  std::string errors;
  auto attempt = [&errors](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      errors += (errors.empty() ? "" : "; ") + std::string(e.what());
    }
  };
  RenderTiming ignored;
  RenderTiming& timing = o.timing ? *o.timing : ignored;
  if (o.png || o.mp4) {
    auto t0 = Clock::now();
    Frames frames(run, v, caption, o);
    timing.setup_s = seconds(t0, Clock::now());
    if (o.mp4) {
      attempt([&] {
        const fs::path mp4 = d / "rollout.mp4";
        if (writeVideo(run, frames, o, mp4.string()) > 0) {
          written.push_back("rollout.mp4");
        } else {
          fs::remove(mp4);  // stopped before its first frame: no video rather than an empty one
        }
      });
    }
    if (o.png && !(o.stop && o.stop())) {
      t0 = Clock::now();
      attempt([&] {
        std::vector<unsigned char> rgb;
        frames.draw(run.log().rows() - 1, rgb);
        writePng((d / "final.png").string(), rgb, o.width, o.height);
        written.push_back("final.png");
      });
      timing.final_png_s = seconds(t0, Clock::now());
    }
  }
  if (o.png && !(o.stop && o.stop())) {
    const auto t0 = Clock::now();
    attempt([&] { writePlots(run, v, o, dir, written); });
    timing.plots_s = seconds(t0, Clock::now());
  }
  if (!errors.empty()) throw std::runtime_error(errors);
}

}  // namespace robosim::render
