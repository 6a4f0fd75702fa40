// mass_pulley_ilc (seed 000 ex. 3): trials of one run, rigid and elastic cable, the log's trial
// column, the video of the trials one after another.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/param_name.h"
#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::mass_pulley_ilc_test {
namespace {

namespace fs = std::filesystem;
using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("mass_pulley_ilc", args); }

class Cables : public ::testing::TestWithParam<const char*> {};
TEST_P(Cables, TrialsConvergeAsTheClosedFormSays) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run(std::string("--check --quiet --render none --set cable=") + GetParam() + " --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = readSummary(dir);
  EXPECT_EQ(s["trials"], 4);
  EXPECT_EQ(s["steps"], 4 * 5000);
  const auto v = s["values"];
  ASSERT_EQ(v["theta_iter"].size(), 4u);
  ASSERT_EQ(v["v_iter"].size(), 4u);
  EXPECT_EQ(v["iterations_to_converge"], 2);
  EXPECT_EQ(s["model"], std::string("models/mass_pulley_") + GetParam() + ".xml");
  // The log has one block of rows per trial, each restarting at t = 0.
  std::ifstream log(dir + "/log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,trial,", 0), 0u) << header;
}
INSTANTIATE_TEST_SUITE_P(Both, Cables, ::testing::Values("rigid", "elastic"), test::NamedByArgs());

TEST(MassPulleyIlc, ShortTrialsDoNotSettleAndTheSeedsArgumentIsNotApplied) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --duration 2 --out " + dir).code, 0);
  const auto s = readSummary(dir);
  const auto c = test::findCheck(s, "steady_state_iterations");
  ASSERT_FALSE(c.is_null()) << "no check steady_state_iterations";
  EXPECT_TRUE(c["skipped"].get<bool>());
  EXPECT_FALSE(c["required"].get<bool>());
  EXPECT_EQ(s["values"]["iterations_to_converge"], 3);
}

// The elastic cable in compression is said, as the rigid one's would-be slack is (issue 17's case).
TEST(MassPulleyIlc, ACompressedElasticCableIsNoted) {
  const std::string dir = freshDir(test::testName());
  const test::Result r = run("--quiet --render none --set cable=elastic --set K=80 --set B=1 --set M=2 --set KP=30 "
                             "--set KD=5 --set theta_d=0.2 --set q0=0.1,0 --set qd0=0.5,0 --out " + dir);
  ASSERT_NE(r.code, 2) << r.output;
  const auto s = readSummary(dir);
  EXPECT_LT(s["values"]["min_cable_tension"].get<double>(), 0);
  bool noted = false;
  for (const auto& n : s["notes"]) noted = noted || n.get<std::string>().find("elastic cable is compressed") != std::string::npos;
  EXPECT_TRUE(noted) << s["notes"].dump();
  // The defaults keep it in tension: no such note.
  const auto d = readSummary(test::defaultRun("mass_pulley_ilc"));
  for (const auto& n : d["notes"]) EXPECT_EQ(n.get<std::string>().find("compressed"), std::string::npos) << n;
}

TEST(MassPulleyIlc, TheVideoShowsEveryTrial) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--quiet --render mp4 --duration 1 --set iterations=3 --width 160 --height 120 --fps 10 --out " + dir).code, 0);
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                          "-of csv=p=0 " + dir + "/rollout.mp4";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[64] = {0};
  ASSERT_NE(fgets(buf, sizeof(buf), p), nullptr);
  pclose(p);
  EXPECT_EQ(std::atoi(buf), 30) << "3 trials x 1 s x 10 fps";
}

TEST(MassPulleyIlc, RejectsAFractionalIterationCount) {
  const test::Result r = run("--quiet --render none --set iterations=2.5 --out " + freshDir(test::testName()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("whole number"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robosim::mass_pulley_ilc_test
