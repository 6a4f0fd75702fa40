// Every log column a scenario's evaluate() and visuals() read is one its plan declares (Plan::reads)
// or one every log has (t, trial, each joint's q and q̇), so that the declaration, resolved against the
// log's schema before anything runs (a misspelt name: exit 2 before the run), is the whole truth.
// What a scenario reads is traced while it evaluates its default run (sim::Recorder::traceLookups)
// and read off the pictures it asks for (plot series, the HUD, markers, segments, traced frames).
#include <algorithm>
#include <set>
#include <unordered_set>

#include <gtest/gtest.h>

#include "scenarios/catalog.h"
#include "tests/support/scenario_names.h"
#include "tests/support/simulated_default.h"
#include "scenarios/runner.h"

namespace robosim::declared_reads_test {
namespace {

class DeclaredReads : public ::testing::TestWithParam<std::string> {};

TEST_P(DeclaredReads, EveryColumnReadIsDeclared) {
  const test::SimulatedDefault sim = test::simulateDefault(GetParam());
  scenarios::Runner& runner = *sim.runner;
  const scenarios::Run& run = runner.run();
  ASSERT_TRUE(run.completed()) << run.failure();

  std::unordered_set<std::string> read;
  run.log().traceLookups(&read);
  scenarios::Report report;
  runner.evaluate(report);
  const scenarios::Visuals v = runner.visuals();
  run.log().traceLookups(nullptr);
  for (const auto& h : v.hud) read.insert(h.column);
  for (const auto& p : v.plots) {
    for (const auto& s : p.series) read.insert(s.column);  // empty: drawn from its own x, y
  }
  for (const std::string& c : v.marker_columns) read.insert(c);
  for (const auto& s : v.segments) {
    for (const std::string& c : s.origin) read.insert(c);
    for (const std::string& c : s.direction) read.insert(c);
  }
  std::vector<std::string> frames = v.keep_in_view;
  if (!v.trace.empty()) frames.push_back(v.trace);
  for (const std::string& f : frames) {
    for (const char* axis : {"_x", "_y", "_z"}) read.insert(f + axis);
  }
  ASSERT_GT(report.checks().size(), 0u) << "the default run was evaluated";

  // Declared, or there by construction: t, trial, q, q̇, the traced frames' positions and the
  // scenario's own derived columns (a misspelt name in a reader of those is still undeclared).
  const scenarios::Plan& plan = runner.plan();
  std::set<std::string> allowed(plan.reads.begin(), plan.reads.end());
  for (const auto& r : plan.own_law_reads) allowed.insert(r.column);
  allowed.insert({"t", "trial", ""});
  allowed.insert(run.qColumns().begin(), run.qColumns().end());
  allowed.insert(run.qdColumns().begin(), run.qdColumns().end());
  for (const std::string& f : plan.traced) allowed.insert({f + "_x", f + "_y", f + "_z"});
  for (const auto& d : plan.derived) allowed.insert(d.name);
  std::vector<std::string> undeclared;
  for (const std::string& name : read) {
    if (!allowed.count(name)) undeclared.push_back(name);
  }
  std::sort(undeclared.begin(), undeclared.end());
  std::string list;
  for (const std::string& name : undeclared) list += " " + name;
  EXPECT_TRUE(undeclared.empty()) << GetParam() << " reads columns its plan does not declare (Plan::reads):" << list;
}

INSTANTIATE_TEST_SUITE_P(Catalog, DeclaredReads, ::testing::ValuesIn(test::scenarioNames()), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace robosim::declared_reads_test
