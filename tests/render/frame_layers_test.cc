// Frames drawn as layers (render/frame_layers.h: the floors and sky once, the rest over them in the
// rectangle it covers) are the frames drawn in one pass: in a scene made to try the edges of the
// method (the sky, the image's border, a body dipping below the floor, a see-through one) and in
// every scenario's default run. The one-pass frame is MuJoCo's own mjr_render of the whole scene.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "render/run_renderer.h"
#include "render/scene_renderer.h"
#include "sim/model_loader.h"
#include "tests/support/scenario_names.h"
#include "tests/support/simulated_default.h"

namespace robosim::render {
namespace {

struct Difference {
  double mean = 0;       // mean |a - b| over every channel of every pixel
  long pixels = 0;       // pixels where a channel differs by more than 8
  double share = 0;      // their share of the image
};

Difference compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  Difference d;
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size() || a.empty()) return d;
  long differ = 0;
  double sum = 0;
  for (size_t i = 0; i < a.size(); i += 3) {
    int most = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int(a[i + c]) - int(b[i + c]));
      sum += e;
      most = std::max(most, e);
    }
    differ += most > 8;
  }
  d.mean = sum / a.size();
  d.pixels = differ;
  d.share = double(differ) / double(a.size() / 3);
  return d;
}

// A floor, the sky, a ball on a vertical slide (qpos[0]: its height [m]) and a box on a horizontal one
// (qpos[1]: its x [m]); `box_alpha` < 1 makes the box see-through.
std::string sceneModel(const std::string& name, double box_alpha) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream f(path);
  f << R"(<mujoco>
  <visual><quality shadowsize="0" offsamples="4"/><headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.93 0.95 0.98" rgb2="0.62 0.72 0.84" width="128" height="128"/>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.82 0.84 0.86" rgb2="0.70 0.72 0.75"/>
    <material name="grid" texture="grid" texrepeat="2 2" texuniform="true"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="grid"/>
    <body name="ball"><joint name="lift" type="slide" axis="0 0 1"/>
      <geom type="sphere" size="0.3" rgba="0.85 0.55 0.2 1"/></body>
    <body name="box" pos="0 0.8 0.4"><joint name="shift" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.2 0.2 0.2" rgba="0.25 0.45 0.75 )"
    << box_alpha << R"("/></body>
  </worldbody>
</mujoco>)";
  return path;
}

// The ball high, the ball and box at the image's edge (part of them beyond it), the ball resting on
// the floor, then the view turned to look down (the floor fills it: no sky) and the sky switched on:
// as layers, each the one-pass frame (MuJoCo's own mjr_render, mjr_overlay and mjr_readPixels), the
// HUD's text and box on top; with multisampling and without (--quality draft).
TEST(FrameLayers, AFrameOfLayersIsTheFrameDrawnInOnePass) {
  auto m = sim::loadModel(sceneModel("layers_scene.xml", 1));
  for (int samples : {-1, 0}) {
    SceneRenderer layered(m.get(), 640, 360, samples), one_pass(m.get(), 640, 360, samples);
    one_pass.setLayered(false);
    const std::vector<Eigen::Vector3d> framed{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)};
    for (SceneRenderer* r : {&layered, &one_pass}) r->frame(framed, View::kOblique);
    ASSERT_TRUE(layered.drawsSkybox()) << "the horizon is in view: the sky is part of the background";
    const Polyline path{{Eigen::Vector3d(-1, -1, 0.05), Eigen::Vector3d(1, 0.5, 0.6)}, {0.1f, 0.6f, 0.2f, 1}, 0.02};
    const double poses[][2] = {{1.0, 0.0}, {0.3, 0.0}, {2.5, 3.5}, {0.3, -4.0}};
    long frames = 0;
    const auto same = [&](const double* q, const std::string& what) {
      std::vector<unsigned char> a, b;
      layered.render(q, {path}, "height\nx", "+1.0\n+0.0", "caption", a);
      one_pass.render(q, {path}, "height\nx", "+1.0\n+0.0", "caption", b);
      ++frames;
      const Difference d = compare(a, b);
      // Nothing lies on anything else here: the pictures agree but for rounding at a few edge pixels.
      EXPECT_LE(d.pixels, 3) << what << ", samples " << samples;
      EXPECT_LT(d.mean, 0.01) << what << ", samples " << samples;
    };
    for (const auto& q : poses) same(q, "ball at " + std::to_string(q[0]) + " m, box at " + std::to_string(q[1]) + " m");
    for (SceneRenderer* r : {&layered, &one_pass}) r->frame(framed, View::kTopDown);
    EXPECT_FALSE(layered.drawsSkybox()) << "from above, the floor fills the view";
    same(poses[0], "from above");
    for (SceneRenderer* r : {&layered, &one_pass}) r->setSkybox(true);
    same(poses[1], "from above, the sky drawn");
    EXPECT_EQ(layered.frameCounts().layered, frames) << "samples " << samples;
    EXPECT_EQ(layered.frameCounts().whole, 0);
    EXPECT_GT(layered.frameCounts().foreground_px, 0);
    EXPECT_LT(layered.frameCounts().foreground_px, frames * 640 * 360) << "the foreground is a part of the image";
    EXPECT_EQ(one_pass.frameCounts().layered, 0);
  }
}

// Where the floor would hide part of a body (the ball sunk into it), or a body is see-through (its
// alpha is not its coverage), the frame is drawn in one pass: exactly the one-pass frame.
TEST(FrameLayers, ABodyBelowTheFloorOrSeeThroughIsDrawnInOnePass) {
  for (double box_alpha : {1.0, 0.5}) {
    auto m = sim::loadModel(sceneModel("layers_scene_" + std::to_string(box_alpha) + ".xml", box_alpha));
    SceneRenderer layered(m.get(), 320, 180), one_pass(m.get(), 320, 180);
    one_pass.setLayered(false);
    const std::vector<Eigen::Vector3d> framed{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)};
    for (SceneRenderer* r : {&layered, &one_pass}) r->frame(framed, View::kOblique);
    const double sunk[2] = {0.1, 0.0};  // the ball's lowest point 0.2 m below the floor
    std::vector<unsigned char> a, b;
    layered.render(sunk, {}, "", "", "", a);
    one_pass.render(sunk, {}, "", "", "", b);
    EXPECT_EQ(a, b) << "box alpha " << box_alpha;
    EXPECT_EQ(layered.frameCounts().whole, 1) << "box alpha " << box_alpha;
    const double high[2] = {1.0, 0.0};
    layered.render(high, {}, "", "", "", a);
    one_pass.render(high, {}, "", "", "", b);
    if (box_alpha < 1) {
      EXPECT_EQ(layered.frameCounts().layered, 0) << "a see-through box: one pass";
      EXPECT_EQ(a, b);
    } else {
      EXPECT_EQ(layered.frameCounts().layered, 1) << "the ball above the floor again: layers";
      EXPECT_LE(compare(a, b).pixels, 3);
    }
  }
}

// Every scenario: frames through its video (the first, two between, the last), drawn as layers and in
// one pass, are the same picture but for a few pixels where two lines lie on one another (the path and
// the trace along it: which one shows is a matter of depth rounding, different for the rectangle's
// narrower frustum). A scenario whose model or lines are see-through is drawn in one pass.
class LayeredFrames : public ::testing::TestWithParam<std::string> {};

TEST_P(LayeredFrames, AreTheOnePassFrames) {
  const test::SimulatedDefault sim = test::simulateDefault(GetParam());
  const scenarios::Run& run = sim.runner->run();
  const scenarios::Visuals& visuals = sim.runner->visuals();
  RunRenderOptions o;
  o.width = 640;
  o.height = 360;
  const size_t last = run.log().rows() - 1;
  const std::vector<size_t> rows{0, last / 3, 2 * last / 3, last};
  long layered_count = -1, one_pass_count = -1;
  const auto layered = drawFrames(run, visuals, GetParam(), o, rows, &layered_count);
  o.layered = false;
  const auto one_pass = drawFrames(run, visuals, GetParam(), o, rows, &one_pass_count);
  ASSERT_EQ(layered.size(), rows.size());
  ASSERT_EQ(one_pass.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const Difference d = compare(layered[i], one_pass[i]);
    EXPECT_LT(d.share, 5e-4) << "row " << rows[i];
    EXPECT_LT(d.mean, 0.05) << "row " << rows[i];
  }
  EXPECT_EQ(one_pass_count, 0);
  // See-through: a geom (or its material), a site or a tendon of the model, or a line of the visuals,
  // with an alpha strictly between 0 and 1.
  bool see_through = false;
  const mjModel* m = run.plant();
  const auto partly = [](float a) { return a > 0 && a < 0.995f; };
  for (int g = 0; g < m->ngeom; ++g) {
    see_through |= partly(m->geom_rgba[4 * g + 3]) || (m->geom_matid[g] >= 0 && partly(m->mat_rgba[4 * m->geom_matid[g] + 3]));
  }
  for (int i = 0; i < m->nsite; ++i) see_through |= partly(m->site_rgba[4 * i + 3]);
  for (int i = 0; i < m->ntendon; ++i) see_through |= partly(m->tendon_rgba[4 * i + 3]);
  for (const auto& l : visuals.lines) see_through |= partly(l.rgba[3]);
  for (const auto& s : visuals.segments) see_through |= partly(s.rgba[3]);
  if (!see_through) EXPECT_GT(layered_count, 0) << "an opaque scene above its floor is drawn as layers";
}

INSTANTIATE_TEST_SUITE_P(Catalog, LayeredFrames, ::testing::ValuesIn(test::scenarioNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace robosim::render
