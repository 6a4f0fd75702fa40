// Fake run folders for the report tests: a summary.json and whichever files a test wants beside it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/seed_answers.h"

namespace robosim::report::test {

inline nlohmann::json summary(const std::string& scenario, int passed, int failed, const std::string& status = "ok") {
  return {{"scenario", scenario},
          {"seed", "000 ex. 2"},
          {"model", "models/fixture_model.xml"},
          {"controller", "task_frame_fl"},
          {"dt", 0.001},
          {"duration", 3.0},
          {"trials", 1},
          {"steps", 3000},
          {"wall_s", 0.026},
          {"status", status},
          {"counts", {{"passed", passed}, {"failed", failed}, {"skipped", 0}}},
          {"checks", nlohmann::json::array()},
          {"values", nlohmann::json::object()},
          {"notes", nlohmann::json::array()},
          {"outputs", {"summary.json", "log.csv", "final.png", "plots/position.png"}}};
}

inline void writeFile(const std::filesystem::path& p, const std::string& content) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << content;
}

// files: paths relative to dir to create (non-empty placeholders; the page only links them).
inline void writeRun(const std::filesystem::path& dir, const nlohmann::json& s, const std::vector<std::string>& files) {
  writeFile(dir / "summary.json", s.dump(2));
  for (const auto& f : files) writeFile(dir / f, "placeholder");
}

inline SeedAnswers fixtureAnswers() {
  return parseSeedAnswers(R"yaml(
seeds: {"000": "Robotics 2, 2022-09-09"}
errata:
  - {id: 24, seed: "000 ex. 2", scenarios: [rp_task_frame_fl], where: "eq. (22)", says: "`a` < b", correct: "c"}
scenarios:
  rp_task_frame_fl:
    exercise: "An RP robot tracks a line."
    values:
      # Inputs of the report's printed-answer comparison, not expected values of the exercise: the
      # scenario derives and checks u0 itself (rp_task_frame_fl.cc, M q'' + c from eq. (6)'s closed
      # form); 629.85 printed as 629.8 is the half-unit rounding edge the report tests exercise.
      u0: {unit: "N m, N", printed: [629.8, -244.8], where: "eq. (9)"}
      qd0: {unit: "rad/s", printed: [7.6055, -12.2087], where: "eq. (22)", erratum: 24}
      p_half: {unit: "m", printed: [1.0, 2.0]}
      absent: {unit: "s", printed: 1}
)yaml",
                          "fixture.yaml");
}

}  // namespace robosim::report::test
