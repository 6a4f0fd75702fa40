// Every frame shows the whole exercise (issue 18): for every scenario's default run, every geom's
// bounding sphere and every point of its drawn paths and trace lies inside the image, in every frame
// of its video and in final.png (render::checkFraming, with the camera the renderer fits).
#include <gtest/gtest.h>

#include "render/run_renderer.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"
#include "tests/support/scenario_names.h"
#include "tests/support/simulated_default.h"

namespace robosim::framing_test {
namespace {

class Framing : public ::testing::TestWithParam<std::string> {};

TEST_P(Framing, EveryFrameShowsEveryGeomPathAndTrace) {
  const test::SimulatedDefault sim = test::simulateDefault(GetParam());
  const scenarios::Runner& runner = *sim.runner;
  const scenarios::ScenarioInfo& info = sim.info;
  render::RunRenderOptions o;
  o.width = 320;  // the camera depends on the aspect only: 16:9 as the default 1280 x 720
  o.height = 180;
  o.time_scale = info.video_time_scale;
  const render::FramingReport r = render::checkFraming(runner.run(), runner.visuals(), o);
  EXPECT_GT(r.frames, 0);
  EXPECT_EQ(r.outside, 0) << r.outside << " of " << r.frames << " frames leave something out of view: first " << r.first;
}

INSTANTIATE_TEST_SUITE_P(Catalog, Framing, ::testing::ValuesIn(test::scenarioNames()), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace robosim::framing_test
