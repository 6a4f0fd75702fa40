// The page's data from run folders: links relative to the page, files the run did not write left
// out, values beside the printed answers with their verdicts, the model file found.
#include "report/page_data.h"

#include <gtest/gtest.h>

#include "tests/report/run_fixture.h"
#include "tests/support/run_binary.h"

namespace robosim::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::summary;
using test::writeRun;

const json* valueRow(const json& card, const std::string& key) {
  for (const auto& v : card["values"]) {
    if (v["key"] == key) return &v;
  }
  return nullptr;
}

TEST(PageData, IndexLinksArePrefixedByTheRunFolderAndMissingFilesAreLeftOut) {
  const fs::path out = robosim::test::freshDir(robosim::test::testName());
  writeRun(out / "rp_task_frame_fl", summary("rp_task_frame_fl", 5, 0), {"final.png", "log.csv", "plots/position.png"});
  // --render png: no video; not listed in outputs, so no plot either.
  json s = summary("mass_pulley_pid", 5, 1, "checks_failed");
  s["outputs"] = {"summary.json", "final.png"};
  writeRun(out / "mass_pulley_pid", s, {"final.png"});
  const json page = pageData(readOutFolder(out), test::fixtureAnswers(), out, false);
  ASSERT_EQ(page["runs"].size(), 2u);
  const json& rp = page["runs"][0];  // the catalog's order: rp_task_frame_fl first
  EXPECT_EQ(rp["name"], "rp_task_frame_fl");
  EXPECT_EQ(rp["final_png"], "rp_task_frame_fl/final.png");
  EXPECT_EQ(rp["plots"][0]["href"], "rp_task_frame_fl/plots/position.png");
  EXPECT_EQ(rp["has_video"], false);
  EXPECT_EQ(rp["files"].size(), 2u);  // summary.json, log.csv
  const json& pid = page["runs"][1];
  EXPECT_EQ(pid["has_plots"], false);
  EXPECT_EQ(pid["files"].size(), 1u) << "no log.csv: no link";
  EXPECT_EQ(pid["status_class"], "fail");
  EXPECT_EQ(page["totals"]["passed"], 10);
  EXPECT_EQ(page["totals"]["failed"], 1);
  EXPECT_EQ(page["totals"]["not_ok"], 1);
}

TEST(PageData, ASingleRunsLinksAreItsOwnFiles) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  writeRun(dir, summary("rp_task_frame_fl", 5, 0), {"final.png", "rollout.mp4", "plots/position.png"});
  const json page = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true);
  const json& card = page["runs"][0];
  EXPECT_EQ(card["final_png"], "final.png");
  EXPECT_EQ(card["video"], "rollout.mp4");
  EXPECT_EQ(card["has_video"], true);
  EXPECT_EQ(card["files"][0]["href"], "summary.json");
  EXPECT_EQ(card["exercise"], "An RP robot tracks a line.");
  EXPECT_EQ(card["seed_title"], "Robotics 2, 2022-09-09");
  EXPECT_EQ(card["errata"][0]["id"], 24);
}

TEST(PageData, ValuesBesideThePrintedAnswerWithTheirVerdict) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("rp_task_frame_fl", 5, 0);
  s["values"] = {{"u0", {629.8500000000001, -244.80000000000004}},
                 {"qd0", {-2.7411, -4.4002}},
                 {"p_half", {1.2, 2.0}},
                 {"A", 9.0},
                 {"dh_table", json::parse(R"([{"a": 0, "d": 0.1}, {"a": 0.015, "d": 0}])")}};
  writeRun(dir, s, {});
  const json card = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true)["runs"][0];
  // The table's order first, then the rest by name; a value the table lacks is simply skipped.
  std::vector<std::string> keys;
  for (const auto& v : card["values"]) keys.push_back(v["key"]);
  EXPECT_EQ(keys, (std::vector<std::string>{"u0", "qd0", "p_half", "A", "dh_table"}));
  EXPECT_EQ((*valueRow(card, "u0"))["verdict"], "agree");
  EXPECT_EQ((*valueRow(card, "u0"))["unit"], "N m, N");
  EXPECT_EQ((*valueRow(card, "u0"))["printed"], "(629.8, -244.8)");
  EXPECT_EQ((*valueRow(card, "u0"))["lines"][0], "(629.85, -244.8)");
  EXPECT_EQ((*valueRow(card, "qd0"))["verdict"], "erratum");
  EXPECT_EQ((*valueRow(card, "qd0"))["erratum"], 24);
  EXPECT_EQ((*valueRow(card, "p_half"))["verdict"], "differs");
  EXPECT_EQ((*valueRow(card, "p_half"))["verdict_label"], "differs, no erratum recorded");
  EXPECT_EQ((*valueRow(card, "A"))["verdict"], "none");
  EXPECT_EQ((*valueRow(card, "A"))["unit"], "");
  EXPECT_EQ((*valueRow(card, "dh_table"))["lines"].size(), 2u);
}

TEST(PageData, ARunOnOtherDataIsNotComparedWithTheSeed) {
  // --set kp_t=25: the seed answers the exercise's own data. An integrator alone changes no datum.
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("rp_task_frame_fl", 5, 0);
  s["values"] = {{"u0", {629.8500000000001, -244.80000000000004}}, {"p_half", {1.2, 2.0}}};
  s["params_set"] = {"integrator"};
  writeRun(dir, s, {});
  json card = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true)["runs"][0];
  EXPECT_EQ((*valueRow(card, "u0"))["verdict"], "agree");
  EXPECT_EQ(card["has_data_changed"], false);
  s["params_set"] = {"integrator", "kd_t", "kp_t"};
  writeRun(dir, s, {});
  card = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true)["runs"][0];
  EXPECT_EQ(card["has_data_changed"], true);
  EXPECT_EQ(card["data_changed"], "kd_t, kp_t");
  for (const char* key : {"u0", "p_half"}) {
    EXPECT_EQ((*valueRow(card, key))["verdict"], "unknown") << key;
    EXPECT_EQ((*valueRow(card, key))["verdict_label"], "not compared") << key;
  }
}

TEST(PageData, AnotherControllerThanTheExercisesLawIsNotComparedWithTheSeed) {
  // --controller computed_torque: the seed answers the law the exercise prescribes.
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("rp_task_frame_fl", 5, 0);
  s["values"] = {{"u0", {629.8500000000001, -244.80000000000004}}};
  s["params_set"] = json::array();
  s["controller"] = "computed_torque";
  s["controller_source"] = "--controller";
  writeRun(dir, s, {});
  const json card = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true)["runs"][0];
  EXPECT_EQ((*valueRow(card, "u0"))["verdict_label"], "not compared");
  EXPECT_NE(card["data_changed"].get<std::string>().find("computed_torque"), std::string::npos) << card["data_changed"];
}

TEST(PageData, ChecksCountsWhenTheSummaryHasNoneAndSkippedChecksWithTheirReason) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("unknown_scenario", 0, 0);
  s.erase("counts");
  s["checks"] = json::parse(R"([
    {"name": "a", "pass": true, "skipped": false, "expected": [1, 2], "actual": [1, 2], "error": 0, "tol": 1e-9, "source": "closed form"},
    {"name": "b", "pass": false, "skipped": false, "expected": 1, "actual": 0, "error": 1, "tol": 0, "source": "Routh"},
    {"name": "c", "pass": null, "skipped": true, "required": true, "reason": "not with servo", "source": "x", "actual": null}])");
  writeRun(dir, s, {});
  const json card = pageData({readRunFolder(dir)}, SeedAnswers{}, dir, true)["runs"][0];
  EXPECT_EQ(card["passed"], 1);
  EXPECT_EQ(card["failed"], 1);
  EXPECT_EQ(card["skipped"], 1);
  EXPECT_EQ(card["checks"][0]["expected"], "(1, 2)");
  EXPECT_EQ(card["checks"][1]["result"], "fail");
  EXPECT_EQ(card["checks"][2]["result"], "skip");
  EXPECT_EQ(card["checks"][2]["result_label"], "skipped (required)");
  EXPECT_EQ(card["checks"][2]["reason"], "not with servo");
  EXPECT_EQ(card["checks"][2]["expected"], "") << "absent: blank";
  EXPECT_EQ(card["has_exercise"], false);
  EXPECT_EQ(card["robot"], "fixture_model") << "no robot in summary or table: the model's name";
}

TEST(PageData, TheWholeRunsTimeWhenTheSummaryHasTimingElseTheSimulations) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  json s = summary("rp_task_frame_fl", 5, 0);
  writeRun(dir, s, {});
  EXPECT_EQ(pageData({readRunFolder(dir)}, SeedAnswers{}, dir, true)["runs"][0]["wall"], "0.026 s");
  s["timing"] = {{"simulate_s", 0.03}, {"plots_s", 0.5}, {"final_png_s", 0.1}, {"video_draw_s", 2.1},
                 {"video_frames", 90}, {"total_s", 2.73}, {"new_phase_s", 0.2}};
  writeRun(dir, s, {});
  const json card = pageData({readRunFolder(dir)}, SeedAnswers{}, dir, true)["runs"][0];
  EXPECT_EQ(card["wall"], "2.73 s");
  ASSERT_EQ(card["timing"].size(), 7u);
  // In the order the phases run, labelled; frames a count; an unknown phase as written, in seconds.
  EXPECT_EQ(card["timing"][0]["label"], "simulate");
  EXPECT_EQ(card["timing"][1]["label"], "video frames");
  EXPECT_EQ(card["timing"][4]["label"], "total");
  EXPECT_EQ(card["timing"][5]["label"], "frames");
  EXPECT_EQ(card["timing"][5]["value"], "90");
  EXPECT_EQ(card["timing"][6]["label"], "new_phase_s");
  EXPECT_EQ(card["timing"][6]["value"], "0.2 s");
}

TEST(PageData, TheModelFileIsFoundAboveTheOutFolderAndLinkedRelatively) {
  const fs::path root = robosim::test::freshDir(robosim::test::testName());
  test::writeFile(root / "models/fixture_model.xml", "<mujoco/>");
  const fs::path dir = root / "out/run";
  writeRun(dir, summary("rp_task_frame_fl", 5, 0), {});
  const json single = pageData({readRunFolder(dir)}, SeedAnswers{}, dir, true)["runs"][0];
  EXPECT_EQ(single["has_model_href"], true);
  EXPECT_EQ(single["model_href"], "../../models/fixture_model.xml");
  const json index = pageData(readOutFolder(root / "out"), SeedAnswers{}, root / "out", false)["runs"][0];
  EXPECT_EQ(index["model_href"], "../models/fixture_model.xml");

  json s = summary("rp_task_frame_fl", 5, 0);
  s["model"] = "models/no_such_model.xml";
  writeRun(dir, s, {});
  const json missing = pageData({readRunFolder(dir)}, SeedAnswers{}, dir, true)["runs"][0];
  EXPECT_EQ(missing["has_model_href"], false);
  EXPECT_EQ(missing["model"], "models/no_such_model.xml");
}

TEST(PageData, ErrataSortedWithCodeSpansAndLinksToTheRunsOnThePage) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  writeRun(dir, summary("rp_task_frame_fl", 5, 0), {});
  const json page = pageData({readRunFolder(dir)}, test::fixtureAnswers(), dir, true);
  ASSERT_EQ(page["errata"].size(), 1u);
  const json& e = page["errata"][0];
  EXPECT_EQ(e["id"], 24);
  EXPECT_EQ(e["scenarios"][0]["href"], "#run-run");
  EXPECT_EQ(e["says"][0]["text"], "a");
  EXPECT_EQ(e["says"][0]["code"], true);
  EXPECT_EQ(e["says"][1]["text"], " < b");
}

TEST(PageData, ABrokenSummaryIsNamedWithItsFault) {
  const fs::path dir = fs::path(robosim::test::freshDir(robosim::test::testName())) / "run";
  test::writeFile(dir / "summary.json", "{\"scenario\": ");
  try {
    readRunFolder(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: not valid JSON"), std::string::npos) << e.what();
  }
  json s = summary("x", 1, 0);
  s["counts"]["passed"] = "one";
  writeRun(dir, s, {});
  try {
    readRunFolder(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'counts.passed' must be an integer"), std::string::npos) << e.what();
  }
}

// Every summary is untrusted input: counts and times out of any real run's range are refused naming
// the field, links stay inside the run folder, and a folder name that is not UTF-8 is shown re-encoded.
std::string folderError(const fs::path& dir) {
  try {
    readRunFolder(dir);
    return "accepted";
  } catch (const std::exception& e) {
    return e.what();
  }
}

TEST(PageData, HostileSummariesAreRefusedOrDefused) {
  const fs::path root = robosim::test::freshDir(robosim::test::testName());
  const auto refusal = [&](const std::string& name, json s) {
    writeRun(root / name, s, {});
    try {
      readRunFolder(root / name);
      return std::string("accepted");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  };
  json huge = summary("rp_task_frame_fl", 1, 0);
  huge["counts"]["passed"] = 9223372036854775807LL;
  EXPECT_NE(refusal("huge_count", huge).find("'counts.passed' must be an integer within 0..1e9"), std::string::npos);
  json negative = summary("rp_task_frame_fl", 1, 0);
  negative["counts"]["failed"] = -1;
  EXPECT_NE(refusal("negative_count", negative).find("counts.failed"), std::string::npos);
  json forever = summary("rp_task_frame_fl", 1, 0);
  forever["timing"] = {{"total_s", 1e308}};
  EXPECT_NE(refusal("forever", forever).find("'timing.total_s' must be a number of seconds within 0..1e9"), std::string::npos);

  // Errors name the file: a number out of range, a summary that is a folder.
  test::writeFile(root / "overflow" / "summary.json", "{\"scenario\": \"rp_task_frame_fl\", \"dt\": 1e400}");
  EXPECT_NE(folderError(root / "overflow").find("overflow/summary.json: not valid JSON"), std::string::npos);
  fs::create_directories(root / "folder" / "summary.json");
  EXPECT_NE(folderError(root / "folder").find("folder/summary.json: cannot be read: a folder, not a regular file"), std::string::npos);

  // A plot path out of the run folder is not linked.
  json escape = summary("rp_task_frame_fl", 1, 0);
  escape["outputs"] = {"summary.json", "plots/../../../../etc/hostname", "plots/ok.png"};
  writeRun(root / "escape", escape, {"plots/ok.png"});
  const RunFolder r = readRunFolder(root / "escape");
  ASSERT_EQ(r.plots.size(), 1u);
  EXPECT_EQ(r.plots[0], "plots/ok.png");

  // A folder name with a byte no UTF-8 text has.
  const fs::path odd = root / std::string("run\xff");
  writeRun(odd, summary("rp_task_frame_fl", 1, 0), {});
  const json page = pageData({readRunFolder(odd)}, test::fixtureAnswers(), root, false);
  const std::string name = page["runs"][0]["name"];
  EXPECT_EQ(name, "run\xef\xbf\xbd") << "U+FFFD in place of the byte";
}

}  // namespace
}  // namespace robosim::report
