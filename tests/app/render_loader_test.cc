// The renderer module (app/render_loader.cc): loaded by the runs that draw and by no other, and a
// module that cannot be loaded is an output error that keeps what was computed.
#include "app/render_loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"
#include "tests/support/run_in_process.h"

namespace robosim::render_loader_test {
namespace {

namespace fs = std::filesystem;

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream all;
  all << maps.rdbuf();
  return all.str().find(library) != std::string::npos;
}

TEST(RenderLoader, OnlyARunThatDrawsLoadsTheRenderer) {
  ASSERT_FALSE(mapped("libOSMesa")) << "the test binary links no renderer";
  const std::string quiet = test::freshDir("render_loader_none");
  const test::Result none = test::runInProcess("energy_decay", "--quiet --render none --out " + quiet);
  ASSERT_EQ(none.code, 0) << none.output;
  EXPECT_FALSE(mapped("librobosim_render_module")) << "--render none loaded the renderer module";
  EXPECT_FALSE(mapped("libOSMesa")) << "--render none loaded OSMesa";
  const std::string drawn = test::freshDir("render_loader_png");
  const test::Result png = test::runInProcess("energy_decay", "--quiet --render png --out " + drawn);
  ASSERT_EQ(png.code, 0) << png.output;
  EXPECT_TRUE(mapped("librobosim_render_module"));
  EXPECT_TRUE(mapped("libOSMesa"));
  EXPECT_GT(fs::file_size(fs::path(drawn) / "final.png"), 1000u);
}

// A renderer module that is missing, or a library that is not one: exit 4 (output failed), with the
// log and summary of the completed run written and the reason in the summary.
void expectOutputFailure(const std::string& module, const std::string& reason) {
  const std::string dir = test::freshDir(test::testName());
  const test::Result r = test::runCommand("ROBOSIM_RENDER_MODULE=" + module + " " + test::scenarioBinary("energy_decay") +
                                          " --quiet --render png --out " + dir);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "log.csv"));
  const nlohmann::json s = test::readSummary(dir);
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["status"], "output_failed");
  EXPECT_NE(s.dump().find(reason), std::string::npos) << s.dump(1);
  EXPECT_EQ(s["counts"]["failed"], 0) << "the checks were evaluated and pass";
}

TEST(RenderLoader, AMissingModuleIsAnOutputFailure) {
  expectOutputFailure("/nonexistent/librobosim_render_module.so", "cannot load the renderer module /nonexistent/");
}

TEST(RenderLoader, ALibraryThatIsNotTheModuleIsAnOutputFailure) {
  expectOutputFailure("libm.so.6", "the renderer module libm.so.6 has no symbol robosim_render_module");
}

}  // namespace
}  // namespace robosim::render_loader_test
