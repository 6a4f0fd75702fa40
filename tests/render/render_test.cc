// PNG, plots, the offscreen scene and the MP4 encoder, read back with independent decoders
// (libpng's simplified API, libavformat/libavcodec).
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "render/line_plot.h"
#include "render/mp4_writer.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "sim/model_loader.h"

namespace robosim::render {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(Png, RoundTrip) {
  std::vector<unsigned char> rgb(8 * 4 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>(i * 7);
  writePng(tmp("a.png"), rgb, 8, 4);
  int w, h;
  EXPECT_EQ(readPng(tmp("a.png"), w, h), rgb);
  EXPECT_EQ(w, 8);
  EXPECT_EQ(h, 4);
  EXPECT_THROW(writePng("/nonexistent/dir/a.png", rgb, 8, 4), std::runtime_error);
}

TEST(LinePlot, WritesAPngOfTheRequestedSize) {
  PlotSpec spec;
  spec.title = "test";
  spec.xlabel = "t [s]";
  spec.ylabel = "e [m]";
  PlotSeries s{"sin", {}, {}};
  for (int i = 0; i < 100; ++i) {
    s.x.push_back(i * 0.01);
    s.y.push_back(std::sin(i * 0.1));
  }
  spec.series = {s};
  spec.width = 400;
  spec.height = 300;
  writeLinePlot(tmp("plot.png"), spec);
  int w, h;
  const auto rgb = readPng(tmp("plot.png"), w, h);
  EXPECT_EQ(w, 400);
  EXPECT_EQ(h, 300);
  size_t dark = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) dark += rgb[i] < 100;
  EXPECT_GT(dark, 500u) << "axes, labels and the curve are drawn";
  EXPECT_THROW(writeLinePlot("/nonexistent/dir/p.png", spec), std::runtime_error);
}

// The legend never stretches an axis (issue 18): the y range is the data's, 6 % beyond each end,
// whether the legend finds a corner free of data or has to go outside, right of the axes.
TEST(LinePlot, TheLegendNeverStretchesAnAxis) {
  PlotSpec crossing;  // like polar2r_adaptive's estimates: curves through every corner, -3 .. 10
  for (int k = 0; k < 4; ++k) {
    PlotSeries s{"rho" + std::to_string(k + 1) + "_hat", {}, {}};
    for (int i = 0; i <= 300; ++i) {
      s.x.push_back(i * 0.1);
      s.y.push_back(3.5 + 6.5 * std::sin(0.7 * i * 0.1 + k));
    }
    crossing.series.push_back(s);
  }
  const LinePlotFrame outside = linePlotFrame(crossing);
  EXPECT_TRUE(outside.legend_outside);
  EXPECT_NEAR(outside.ymin, -3 - 0.06 * 13, 1e-3);
  EXPECT_NEAR(outside.ymax, 10 + 0.06 * 13, 1e-3);
  EXPECT_NO_THROW(writeLinePlot(tmp("outside.png"), crossing));

  PlotSpec low;  // the upper half empty: the legend inside, the axis still the data's
  PlotSeries s{"e", {}, {}};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i);
    s.y.push_back(i < 50 ? -1.0 : 1.0);  // a step: the top-left corner is free
  }
  low.series = {s};
  const LinePlotFrame inside = linePlotFrame(low);
  EXPECT_FALSE(inside.legend_outside);
  EXPECT_NEAR(inside.ymin, -1 - 0.12, 1e-12);
  EXPECT_NEAR(inside.ymax, 1 + 0.12, 1e-12);
}

TEST(LinePlot, LogarithmicAxisLeavesZerosOut) {
  PlotSpec spec;
  spec.title = "decay";
  spec.xlabel = "t [s]";
  spec.ylabel = "|e| [m]";
  spec.log_y = true;
  PlotSeries s{"exp", {}, {}, PlotSeries::Style::kDotted};
  for (int i = 0; i < 100; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(i == 50 ? 0.0 : -std::exp(-i * 0.1));
  }
  spec.series = {s};
  writeLinePlot(tmp("log.png"), spec);
  int w, h;
  EXPECT_FALSE(readPng(tmp("log.png"), w, h).empty());
}

// A series with no finite point (an undefined estimate at every reading) is a valid plot: the frame,
// the legend and "no finite data", never an error that would fail the run.
TEST(LinePlot, NoFiniteDataIsDrawnAndSaidNotAnError) {
  PlotSpec spec;
  spec.title = "undefined";
  spec.xlabel = "t [s]";
  spec.ylabel = "p [m]";
  PlotSeries s{"p_x", {}, {}};
  for (int i = 0; i < 10; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(NAN);
  }
  spec.series = {s};
  spec.width = 400;
  spec.height = 300;
  ASSERT_NO_THROW(writeLinePlot(tmp("nan.png"), spec));
  int w, h;
  const auto rgb = readPng(tmp("nan.png"), w, h);
  EXPECT_EQ(w, 400);
  size_t dark = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) dark += rgb[i] < 100;
  EXPECT_GT(dark, 500u) << "axes and labels are drawn";
}

TEST(SceneRenderer, DrawsTheModelAndLines) {
  auto m = sim::loadModel("models/rp_planar.xml");
  SceneRenderer r(m.get(), 320, 240);
  r.frame({Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)}, true);
  std::vector<unsigned char> rgb;
  const double q[2] = {0.5, 2.0};
  Polyline line;
  line.points_W = {Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)};
  r.render(q, {line}, "t", "0.0", "caption", rgb);
  ASSERT_EQ(rgb.size(), 320u * 240u * 3u);
  size_t green = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) green += rgb[i + 1] > 150 && rgb[i] < 100 && rgb[i + 2] < 100;
  EXPECT_GT(green, 100u) << "the green path is visible";
  // A marker (the moving reference) from the front view.
  r.frame({Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)}, View::kFront);
  Marker mk;
  mk.p_W = Eigen::Vector3d(0, 0, 0.5);
  mk.rgba = {1.0f, 0.0f, 1.0f, 1.0f};
  mk.radius_m = 0.3;
  r.render(q, {}, {mk}, "", "", "", rgb);
  size_t magenta = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) magenta += rgb[i] > 150 && rgb[i + 1] < 100 && rgb[i + 2] > 150;
  EXPECT_GT(magenta, 50u) << "the marker is visible";
}

// A model of more geoms than the overlays' budget (7000 small spheres, then a red box): all of
// it is drawn, the last geom too.
// --quality draft draws the same scene without multisampling: the same picture but for the edges.
TEST(SceneRenderer, ADraftDiffersFromTheFinalFrameOnlyAtEdges) {
  auto m = sim::loadModel("models/rp_planar.xml");
  ASSERT_GT(m->vis.quality.offsamples, 0) << "the model multisamples its final frames";
  std::vector<unsigned char> final_rgb, draft_rgb;
  const double q[2] = {0.5, 2.0};
  Polyline line;
  line.points_W = {Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)};
  for (int samples : {-1, 0}) {
    SceneRenderer r(m.get(), 320, 240, samples);
    r.frame({Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)}, true);
    r.render(q, {line}, "", "", "", samples < 0 ? final_rgb : draft_rgb);
  }
  ASSERT_EQ(final_rgb.size(), draft_rgb.size());
  size_t differ = 0;
  double sum = 0;
  for (size_t i = 0; i < final_rgb.size(); ++i) {
    const int d = std::abs(int(final_rgb[i]) - int(draft_rgb[i]));
    differ += d > 8;
    sum += d;
  }
  EXPECT_GT(differ, 0u) << "the draft is not multisampled";
  EXPECT_LT(static_cast<double>(differ) / final_rgb.size(), 0.05) << "beyond the edges, the same picture";
  EXPECT_LT(sum / final_rgb.size(), 2.0);
}

// The skybox is skipped where the floor fills the view, and the frame is the same without it.
TEST(SceneRenderer, TheSkyboxIsLeftOutOnlyWhereTheFloorHidesIt) {
  auto m = sim::loadModel("models/rp_planar.xml");  // an 8 m x 8 m floor, seen from above
  SceneRenderer r(m.get(), 320, 240);
  const double q[2] = {0.5, 2.0};
  r.frame({Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)}, true);
  EXPECT_FALSE(r.drawsSkybox());
  std::vector<unsigned char> without, with;
  r.render(q, {}, "", "", "", without);
  r.setSkybox(true);
  r.render(q, {}, "", "", "", with);
  EXPECT_EQ(without, with) << "the floor hides the sky: the same picture";
  r.frame({Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(2, 3, 0)}, View::kFront);  // the horizon in view
  EXPECT_TRUE(r.drawsSkybox());
}

TEST(SceneRenderer, TheFloorSpansTheViewAndThinLinksReadAtAnyDistance) {
  auto m = sim::loadModel("models/rp_planar.xml");  // an 8 m x 8 m floor
  SceneRenderer r(m.get(), 1280, 720);
  // Far beyond the floor's own edges, from above: it grows to the view, so that the sky, drawn or
  // not, changes no pixel.
  r.frame({Eigen::Vector3d(-20, 0, 0), Eigen::Vector3d(20, 30, 0)}, true);
  EXPECT_FALSE(r.drawsSkybox());
  std::vector<unsigned char> floor_only, with_sky;
  const double q[2] = {0.5, 2.0};
  r.render(q, {}, "", "", "", floor_only);
  r.setSkybox(true);
  r.render(q, {}, "", "", "", with_sky);
  EXPECT_EQ(floor_only, with_sky) << "the floor hides the whole sky";
  // A line 1 mm thick seen from ~40 m: drawn 2.5 px in radius at 720 rows, so it reads.
  const Polyline hair{{Eigen::Vector3d(-15, 15, 0), Eigen::Vector3d(15, 15, 0)}, {1, 0, 0, 1}, 0.001};
  std::vector<unsigned char> rgb;
  r.render(q, {hair}, "", "", "", rgb);
  int widest = 0;
  for (int x = 400; x < 880; x += 20) {
    int rows = 0;
    for (int y = 0; y < 720; ++y) {
      const unsigned char* p = &rgb[3 * (y * 1280 + x)];
      rows += p[0] > 150 && p[1] < 110 && p[2] < 110;
    }
    widest = std::max(widest, rows);
  }
  EXPECT_GE(widest, 4) << "the line reads: about 5 px wide";
  EXPECT_LE(widest, 7) << "and is not thicker than it must be";
}

TEST(SceneRenderer, AModelOfManyGeomsIsDrawnWhole) {
  const std::string path = tmp("many_geoms.xml");
  {
    std::ofstream f(path);
    f << "<mujoco><worldbody>\n";
    for (int i = 0; i < 7000; ++i) {
      f << "<geom type=\"sphere\" size=\"0.001\" pos=\"" << 5 + (i % 100) * 0.01 << " " << (i / 100) * 0.01 << " 0\"/>\n";
    }
    f << "<geom type=\"box\" size=\"0.5 0.5 0.5\" rgba=\"1 0 0 1\"/>\n</worldbody></mujoco>\n";
  }
  auto m = sim::loadModel(path);
  SceneRenderer r(m.get(), 160, 120);
  r.frame({Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 0)}, true);
  std::vector<unsigned char> rgb;
  r.render(nullptr, {}, "", "", "", rgb);
  size_t red = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) red += rgb[i] > 150 && rgb[i + 1] < 80 && rgb[i + 2] < 80;
  EXPECT_GT(red, 100u) << "the model's last geom is drawn";
}

TEST(Mp4Writer, ProducesH264Yuv420pWithEveryFrame) {
  const std::string path = tmp("v.mp4");
  {
    Mp4Writer w(path, 64, 48, 25);
    std::vector<unsigned char> rgb(64 * 48 * 3);
    for (int k = 0; k < 50; ++k) {
      std::fill(rgb.begin(), rgb.end(), static_cast<unsigned char>(k * 5));
      w.addFrame(rgb);
    }
    w.finalize();
    EXPECT_EQ(w.framesWritten(), 50);
  }
  AVFormatContext* fmt = nullptr;
  ASSERT_EQ(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr), 0);
  ASSERT_GE(avformat_find_stream_info(fmt, nullptr), 0);
  ASSERT_EQ(fmt->nb_streams, 1u);
  const AVCodecParameters* par = fmt->streams[0]->codecpar;
  EXPECT_EQ(par->codec_id, AV_CODEC_ID_H264);
  EXPECT_EQ(par->format, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(par->width, 64);
  EXPECT_EQ(fmt->streams[0]->nb_frames, 50);
  EXPECT_NEAR(fmt->duration / static_cast<double>(AV_TIME_BASE), 2.0, 0.05);
  avformat_close_input(&fmt);
  EXPECT_THROW(Mp4Writer(tmp("odd.mp4"), 63, 48, 25), std::invalid_argument);
}

// /dev/full: every write fails with ENOSPC, as on a full disk.
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FullDisk, PngAndPlotWritesReportTheReason) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::vector<unsigned char> rgb(64 * 48 * 3, 100);
  EXPECT_NE(messageOf([&] { writePng("/dev/full", rgb, 64, 48); }).find("No space left on device"), std::string::npos);
  PlotSpec spec;
  spec.series = {PlotSeries{"line", {0, 1}, {0, 1}}};
  spec.width = 200;
  spec.height = 150;
  const std::string m = messageOf([&] { writeLinePlot("/dev/full", spec); });
  EXPECT_NE(m.find("/dev/full"), std::string::npos) << m;
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
}

TEST(FullDisk, Mp4WritesReportTheFailure) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string m = messageOf([] {
    Mp4Writer w("/dev/full", 64, 48, 25);
    std::vector<unsigned char> rgb(64 * 48 * 3, 50);
    for (int k = 0; k < 60; ++k) w.addFrame(rgb);
    w.finalize();
  });
  EXPECT_NE(m.find("/dev/full"), std::string::npos) << "an MP4 that cannot be written is an error: " << m;
}

TEST(Mp4Writer, DestructorFinalizesAPlayableFile) {
  const std::string path = tmp("partial.mp4");
  {
    Mp4Writer w(path, 64, 48, 10);
    std::vector<unsigned char> rgb(64 * 48 * 3, 128);
    for (int k = 0; k < 5; ++k) w.addFrame(rgb);
  }  // e.g. an exception unwound past the writer
  AVFormatContext* fmt = nullptr;
  ASSERT_EQ(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr), 0);
  ASSERT_GE(avformat_find_stream_info(fmt, nullptr), 0);
  EXPECT_EQ(fmt->streams[0]->nb_frames, 5);
  avformat_close_input(&fmt);
}

}  // namespace
}  // namespace robosim::render
