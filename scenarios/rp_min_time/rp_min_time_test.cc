// rp_min_time (seed 002 ex. 2): minimum time, scaling and the measured peaks for the seed's data
// and a second data set, a run shorter than the motion, and an offset start. Expected figures from
// an independent derivation (docs/derivations/rp_min_time.py).
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

// A namespace of its own: the folder's files are compiled together (tests/CMakeLists.txt).
namespace robosim::rp_min_time_test {
namespace {

using test::freshDir;
using test::readSummary;

test::Result run(const std::string& args) { return test::runBinary("rp_min_time", args); }

TEST(RpMinTime, TheSeedsData) {
  const std::string dir = test::defaultRun("rp_min_time");
  ASSERT_EQ(readSummary(dir)["status"], "ok") << "the defaults pass every check (--check exits 0)";
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["T"].get<double>(), 3.092264084, 1e-9);
  EXPECT_NEAR(v["T_joint"][0].get<double>(), 1.523013357, 1e-9);
  EXPECT_NEAR(v["scale"][0].get<double>(), 2.030359136, 1e-9);
  EXPECT_NEAR(v["V1_bar"].get<double>(), 0.9850474059, 1e-9);
  EXPECT_NEAR(v["A1_bar"].get<double>(), 0.7277387940, 1e-8);
  // One definition per value: V_bar is the formulas' (joint 2 bang-bang: |dq_2| / T_a,2 = 2.3192 m/s,
  // docs/derivations/rp_min_time.py), V_bar_measured the plant's logged peak, which for joint 2 falls
  // between two rows, up to A_bar dt = 1.5e-3 m/s below.
  EXPECT_EQ(v["V_bar"][0], v["V1_bar"]);
  EXPECT_NEAR(v["V_bar"][1].get<double>(), 2.3191980632, 1e-9);
  const double below = v["V_bar"][1].get<double>() - v["V_bar_measured"][1].get<double>();
  EXPECT_GT(below, 0);
  EXPECT_LE(below, 1.5 * 1e-3);
  EXPECT_EQ(v["profile"][0], "bang-coast-bang");
  EXPECT_EQ(v["profile"][1], "bang-bang");
  EXPECT_NEAR(v["max_line_deviation"].get<double>(), 1.626203020, 1e-5);
  EXPECT_NEAR(v["manip_min"].get<double>(), std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(v["manip_max"].get<double>(), 5, 1e-9);
}

TEST(RpMinTime, ASecondDataSet) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set Pi=1,2 --set Pf=3,-1 --set Vmax=1,1 --set Amax=2,0.5 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["T"].get<double>(), 2.722072273, 1e-9);
  EXPECT_NEAR(v["scale"][0].get<double>(), 1.411204988, 1e-9);
  EXPECT_NEAR(v["A1_bar"].get<double>(), 1.004268383, 1e-8);
  EXPECT_NEAR(v["max_line_deviation"].get<double>(), 0.7280161274, 1e-5);
}

TEST(RpMinTime, AShortRunSkipsWhatNeedsTheEnd) {
  const std::string dir = freshDir(test::testName());
  EXPECT_EQ(run("--check --quiet --render none --duration 1 --out " + dir).code, 1) << "--check fails on required skips";
  int skipped = 0;
  const auto summary = readSummary(dir);
  for (const auto& c : summary["checks"]) skipped += c["skipped"].get<bool>();
  EXPECT_EQ(skipped, 4);
}

TEST(RpMinTime, AnOffsetStartIsCorrectedByTheFeedback) {
  const std::string dir = freshDir(test::testName());
  ASSERT_EQ(run("--check --quiet --render none --set q0=0.7,4.8 --set k=10 --duration 5 --out " + dir).code, 0);
  const auto v = readSummary(dir)["values"];
  EXPECT_NEAR(v["p_final"][0].get<double>(), -1, 1e-6);
  EXPECT_NEAR(v["p_final"][1].get<double>(), 1, 1e-6);
}

TEST(RpMinTime, BadBoundsAreRefused) {
  for (const char* args : {"--set Vmax=0,1", "--set Amax=1", "--set Pf=0,0"}) {
    const test::Result r = run(std::string("--quiet --render none ") + args + " --out " + freshDir(test::testName() + args));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace robosim::rp_min_time_test
