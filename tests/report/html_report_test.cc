// The pages as written: one self-contained file, escaped, written atomically, failures named.
#include "report/html_report.h"

#include <functional>

#include <gtest/gtest.h>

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
