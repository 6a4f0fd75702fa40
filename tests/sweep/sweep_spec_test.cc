// What a sweep varies: the grid and random specifications, the runs they make (in a fixed order,
// the draws of each run a function of the seed and its index alone) and how a point sets parameters.
#include "sweep/sweep_spec.h"

#include <gtest/gtest.h>

#include "sweep/sweep_table.h"

namespace robosim::sweep_spec_test {
namespace {

using scenarios::ParamError;
using scenarios::ParamSet;
using scenarios::ParamSpec;
using namespace robosim::sweep;

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepSpec, GridRangesAndLists) {
  const GridAxis r = parseGrid("KP=20:80:4");
  EXPECT_EQ(r.target.key, "KP");
  EXPECT_EQ(r.values, (std::vector<double>{20, 40, 60, 80}));
  EXPECT_EQ(parseGrid("q0[1]=0.5,1,2").target.column(), "q0[1]");
  EXPECT_EQ(parseGrid("q0[1]=0.5,1,2").values, (std::vector<double>{0.5, 1, 2}));
  EXPECT_EQ(parseGrid("K=3:3:1").values, (std::vector<double>{3}));
}

TEST(SweepSpec, BadGridsAndDistributionsSayWhatIsWrong) {
  EXPECT_NE(refusal([] { parseGrid("KP"); }).find("expected KEY=a:b:n"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("KP=1:2"); }).find("a range is a:b:n"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("KP=1:2:0"); }).find("n must be a whole number"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("KP=1:2:2.5"); }).find("n must be a whole number"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("KP=1,x"); }).find("'x' is not a number"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("KP=1,nan"); }).find("must be finite"), std::string::npos);
  EXPECT_NE(refusal([] { parseGrid("2KP=1"); }).find("is not a parameter name"), std::string::npos);
  EXPECT_NE(refusal([] { parseRandom("M=gauss(1,2)"); }).find("is not uniform(a,b)"), std::string::npos);
  EXPECT_NE(refusal([] { parseRandom("M=uniform(2,1)"); }).find("needs a < b"), std::string::npos);
  EXPECT_NE(refusal([] { parseRandom("M=normal(1,0)"); }).find("needs sigma > 0"), std::string::npos);
  EXPECT_NE(refusal([] { parseRandom("M=uniform(1)"); }).find("takes two numbers"), std::string::npos);
}

TEST(SweepSpec, RunsAreTheProductLastAxisFastestAndSamplesConsecutive) {
  SweepSpec s;
  s.grid = {parseGrid("A=1,2"), parseGrid("B=10,20,30")};
  EXPECT_EQ(runCount(s, 100), 6);
  EXPECT_EQ(runPoint(s, 0).values[0].second, 1);
  EXPECT_EQ(runPoint(s, 0).values[1].second, 10);
  EXPECT_EQ(runPoint(s, 1).values[1].second, 20);
  EXPECT_EQ(runPoint(s, 3).values[0].second, 2);
  EXPECT_EQ(runPoint(s, 5).values[1].second, 30);
  s.random = {parseRandom("C=uniform(0,1)")};
  s.samples = 4;
  EXPECT_EQ(runCount(s, 100), 24);
  EXPECT_EQ(runPoint(s, 3).values[0].second, 1);  // the first point's four samples
  EXPECT_EQ(runPoint(s, 4).values[1].second, 20);
  EXPECT_NE(refusal([&] { runCount(s, 10); }).find("24 runs, above the 10 of --max-runs"), std::string::npos);
}

TEST(SweepSpec, EachRunsDrawsDependOnTheSeedAndItsIndexOnly) {
  SweepSpec s;
  s.random = {parseRandom("M=uniform(0.5,2)"), parseRandom("N=normal(0,1)"), parseRandom("K=choice(1,5,9)")};
  s.samples = 50;
  s.seed = 7;
  const RunPoint late_first = runPoint(s, 42);
  for (long i = 0; i < 50; ++i) runPoint(s, i);
  const RunPoint late_again = runPoint(s, 42);
  ASSERT_EQ(late_first.values.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(late_first.values[k].second, late_again.values[k].second);
  double lo = 10, hi = -10;
  std::set<double> choices;
  for (long i = 0; i < 50; ++i) {
    const RunPoint p = runPoint(s, i);
    lo = std::min(lo, p.values[0].second);
    hi = std::max(hi, p.values[0].second);
    choices.insert(p.values[2].second);
  }
  EXPECT_GE(lo, 0.5);
  EXPECT_LT(hi, 2.0);
  EXPECT_GT(hi - lo, 1.0) << "50 draws spread over the interval";
  EXPECT_EQ(choices, (std::set<double>{1, 5, 9}));
  s.seed = 8;
  EXPECT_NE(runPoint(s, 42).values[0].second, late_first.values[0].second) << "another seed, other draws";
}

TEST(SweepSpec, APointSetsNumbersAndVectorComponentsWithinTheirRanges) {
  ParamSet p({ParamSpec::number("KD", 20, "N s/m", "derivative gain").positive(),
              ParamSpec::vector("q0", {0, 0}, "m", "start"), ParamSpec::choice("law", "a", {"a", "b"}, "law")});
  applyPoint({0, {{{"KD", -1}, 5}, {{"q0", 1}, 0.3}}}, p);
  EXPECT_EQ(p.number("KD"), 5);
  EXPECT_EQ(p.vector("q0")[1], 0.3);
  EXPECT_EQ(p.vector("q0")[0], 0.0);
  EXPECT_NE(refusal([&] { applyPoint({0, {{{"KD", -1}, -1}}}, p); }).find("KD"), std::string::npos);
  EXPECT_NE(refusal([&] { applyPoint({0, {{{"KX", -1}, 1}}}, p); }).find("unknown parameter 'KX'"), std::string::npos);
  EXPECT_NE(refusal([&] { applyPoint({0, {{{"q0", 2}, 1}}}, p); }).find("has 2 components"), std::string::npos);
  EXPECT_NE(refusal([&] { applyPoint({0, {{{"q0", -1}, 1}}}, p); }).find("sweep one component"), std::string::npos);
  EXPECT_NE(refusal([&] { applyPoint({0, {{{"law", -1}, 1}}}, p); }).find("is not a number or a vector"), std::string::npos);
}

TEST(SweepTable, CellsWithCommasAndQuotesRoundTrip) {
  const std::string text = "a, \"b\"";
  EXPECT_EQ(csvCell(text), "\"a, \"\"b\"\"\"");
  EXPECT_EQ(parseCsvLine("1," + csvCell(text) + ",x"), (std::vector<std::string>{"1", text, "x"}));
}

}  // namespace
}  // namespace robosim::sweep_spec_test
