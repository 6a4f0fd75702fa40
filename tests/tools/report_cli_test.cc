// build/tools/report as a user runs it: usage errors and bad folders are exit 2 with a message.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

namespace robosim {
namespace {

namespace fs = std::filesystem;

test::Result report(const std::string& args) {
  return test::runCommand(std::string(ROBOSIM_BINARY_DIR) + "/tools/report " + args);
}

TEST(ReportTool, UsageErrorsAreExitTwoWithAMessage) {
  for (const std::string args : {"", "--frobnicate out", "a b", "--answers /nonexistent.yaml out"}) {
    const test::Result r = report(args);
    EXPECT_EQ(r.code, 2) << "'" << args << "': " << r.output;
    EXPECT_NE(r.output.find("report: "), std::string::npos) << r.output;
  }
  EXPECT_EQ(report("--help").code, 0);
}

TEST(ReportTool, AFolderWithoutRunsIsExitTwoAndWritesNothing) {
  const fs::path dir = test::freshDir("report_empty");
  fs::create_directories(dir);
  const test::Result r = report(dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "index.html"));
  fs::create_directories(dir / "broken");
  std::ofstream(dir / "broken" / "summary.json") << "{ not json";
  const test::Result b = report(dir.string());
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find("summary.json"), std::string::npos) << b.output;
  EXPECT_FALSE(fs::exists(dir / "index.html"));
  // Nested 50 000 levels deep: refused by name, not a stack overflow.
  std::ofstream(dir / "broken" / "summary.json") << "{\"x\": " << std::string(50000, '[') << std::string(50000, ']') << "}";
  const test::Result d = report(dir.string());
  EXPECT_EQ(d.code, 2) << d.output;
  EXPECT_NE(d.output.find("nested deeper than"), std::string::npos) << d.output;
}

// One malformed summary.json among good runs (issue 36, item 16): the page is written with the others
// and names the one left out at its top; the tool says so on stderr and exits 1.
TEST(ReportTool, AMalformedRunIsLeftOutWithANoteNotTheWholePage) {
  const fs::path dir = test::freshDir("report_one_broken");
  const std::string good = (dir / "rp_task_frame_fl").string();
  ASSERT_EQ(test::runCommand(test::scenarioBinary("rp_task_frame_fl") + " --quiet --render none --out " + good).code, 0);
  fs::create_directories(dir / "broken");
  std::ofstream(dir / "broken" / "summary.json") << "{ not json";
  const test::Result r = report(dir.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("report: left out broken: "), std::string::npos) << r.output;
  std::ifstream page(dir / "index.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Run folders left out"), std::string::npos);
  EXPECT_NE(html.find("<code>broken</code>: "), std::string::npos);
  EXPECT_NE(html.find("data-run=\"rp_task_frame_fl\""), std::string::npos) << "the good run is on the page";
}

}  // namespace
}  // namespace robosim
