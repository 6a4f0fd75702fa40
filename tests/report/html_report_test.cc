// The pages as written: one self-contained file, escaped, written atomically, failures named.
#include "report/html_report.h"

#include <functional>

#include <gtest/gtest.h>

#include "report/embedded_files.h"
#include "tests/report/run_fixture.h"
#include "tests/support/run_binary.h"

namespace robosim::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::summary;
using test::writeRun;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool leftoverTmp(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

TEST(HtmlReport, AnIndexOfEveryRunSelfContainedAndReadableOnAPhone) {
  const fs::path out = robosim::test::freshDir(robosim::test::testName());
  writeRun(out / "rp_task_frame_fl", summary("rp_task_frame_fl", 5, 0), {"final.png", "rollout.mp4", "log.csv"});
  writeRun(out / "mass_pulley_pid", summary("mass_pulley_pid", 5, 1, "checks_failed"), {"final.png"});
  writeRun(out / ".staging-123", summary("ft_contact", 1, 0), {});  // a run in progress: not on the page
  writeIndex(out, test::fixtureAnswers());
  const std::string html = read(out / "index.html");
  EXPECT_NE(html.find("<meta name=\"viewport\""), std::string::npos);
  EXPECT_NE(html.find("data-run=\"rp_task_frame_fl\""), std::string::npos);
  EXPECT_NE(html.find("data-run=\"mass_pulley_pid\" data-scenario=\"mass_pulley_pid\" data-status=\"checks_failed\" "
                      "data-passed=\"5\" data-failed=\"1\""),
            std::string::npos);
  EXPECT_EQ(html.find("ft_contact"), std::string::npos);
  EXPECT_NE(html.find("<video controls preload=\"metadata\" playsinline poster=\"rp_task_frame_fl/final.png\" "
                      "src=\"rp_task_frame_fl/rollout.mp4\">"),
            std::string::npos);
  EXPECT_EQ(html.find("mass_pulley_pid/rollout.mp4"), std::string::npos) << "no video: no broken link";
  EXPECT_NE(html.find("id=\"erratum-24\""), std::string::npos);
  EXPECT_NE(html.find(".card {"), std::string::npos) << "the CSS is inlined";
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(html.find("{{"), std::string::npos);
  EXPECT_FALSE(leftoverTmp(out));
}

TEST(HtmlReport, EscapesWhatTheRunsWrite) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("rp_task_frame_fl", 1, 0);
  s["notes"] = {"<script>alert('x')</script> & \"q\""};
  s["values"] = {{"label", "<b>"}};
  writeRun(dir, s, {});
  writeScenarioReport(dir, test::fixtureAnswers());
  const std::string html = read(dir / "report.html");
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt; &amp; &quot;q&quot;"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("<code>a</code> &lt; b"), std::string::npos) << "an erratum's `code` as <code>";
}

TEST(HtmlReport, APlotsDataIsEmbeddedSafelyAndABrokenOneIsSaid) {
  const fs::path root = robosim::test::freshDir(robosim::test::testName());
  json s = summary("rp_task_frame_fl", 1, 0);
  s["outputs"] = {"summary.json", "plots/a.png", "plots/plot_data.json"};
  writeRun(root / "run", s, {"plots/a.png"});
  // A title that would end the script element, were it pasted in as it is.
  const json data = {{"format", "robosim plot data 1"},
                     {"video", nullptr},
                     {"plots", {{{"file", "a.png"}, {"title", "</script><!-- <b>"}, {"axis", "run_time"},
                                 {"x", {0, 1}}, {"series", json::array()}}}}};
  test::writeFile(root / "run" / "plots" / "plot_data.json", data.dump());
  writeScenarioReport(root / "run", test::fixtureAnswers());
  const std::string html = read(root / "run" / "report.html");
  const size_t at = html.find("<script type=\"application/json\" class=\"plot-data\">");
  ASSERT_NE(at, std::string::npos);
  const size_t end = html.find("</script>", at);
  const std::string embedded = html.substr(at, end - at);
  EXPECT_EQ(embedded.find('<', 1), std::string::npos) << "every '<' of the data escaped";
  EXPECT_NE(embedded.find("\\u003c/script>\\u003c!-- \\u003cb>"), std::string::npos);
  EXPECT_EQ(json::parse(embedded.substr(embedded.find('>') + 1))["plots"][0]["title"], "</script><!-- <b>");
  EXPECT_NE(html.find("<figure class=\"plot\" data-file=\"a.png\">"), std::string::npos);
  EXPECT_EQ(html.find("plot_data.json\" alt"), std::string::npos) << "the data is not shown as a picture";
  if (*embedded::kUplotJs != '\0') {
    EXPECT_NE(html.find("window.robosimPlots"), std::string::npos) << "report/templates/plots.js is inlined";
    EXPECT_NE(html.find("uPlot"), std::string::npos) << "uPlot is inlined";
  } else {
    ADD_FAILURE() << "this build has no uPlot (report/web/node_modules): the pages have no interactive plots";
  }

  test::writeFile(root / "run" / "plots" / "plot_data.json", "{\"plots\": 3}");
  writeScenarioReport(root / "run", test::fixtureAnswers());
  const std::string broken = read(root / "run" / "report.html");
  EXPECT_EQ(broken.find("class=\"plot-data\""), std::string::npos);
  EXPECT_NE(broken.find("No interactive plots: plots/plot_data.json is not a robosim plot data file (no &quot;plots&quot; list)"),
            std::string::npos);
  EXPECT_NE(broken.find("<img src=\"plots/a.png\""), std::string::npos) << "the PNG stays";
}

TEST(HtmlReport, FailuresNameTheFileAndTheReasonAndLeaveNoTemporaryFile) {
  const fs::path root = robosim::test::freshDir(robosim::test::testName());
  fs::create_directories(root / "empty");
  EXPECT_NE(errorOf([&] { writeIndex(root / "empty"); }).find("empty: no run folder (*/summary.json)"), std::string::npos);
  EXPECT_NE(errorOf([&] { writeIndex(root / "nowhere"); }).find("nowhere: not a folder"), std::string::npos);
  EXPECT_NE(errorOf([&] { writeScenarioReport(root / "empty"); }).find("empty/summary.json: cannot be read"),
            std::string::npos);
  // report.html is a folder: the rename fails (as root no permission would stop the write).
  const fs::path dir = root / "run";
  writeRun(dir, summary("rp_task_frame_fl", 1, 0), {"report.html/keep"});
  const std::string e = errorOf([&] { writeScenarioReport(dir); });
  EXPECT_NE(e.find("run/report.html: cannot be written ("), std::string::npos) << e;
  EXPECT_FALSE(leftoverTmp(dir));
}

TEST(HtmlReport, RewritesAnEarlierPage) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  writeRun(dir, summary("rp_task_frame_fl", 1, 0), {});
  writeScenarioReport(dir);
  writeRun(dir, summary("rp_task_frame_fl", 1, 1, "checks_failed"), {});
  writeScenarioReport(dir);
  EXPECT_NE(read(dir / "report.html").find("data-failed=\"1\""), std::string::npos);
}

}  // namespace
}  // namespace robosim::report
