// docs/seed-answers.yaml and each scenarios/<name>/seed_answers.yaml: the parser, their assembly into
// one document, and the files against docs/seed-errata.md (the prose they are the machine-readable form
// of) and the catalog of scenarios.
#include "report/seed_answers.h"

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scenarios/catalog.h"

namespace robosim::report {
namespace {

const std::string kDocs = std::string(ROBOSIM_SOURCE_DIR) + "/docs/";

std::string errorOf(const std::string& yaml) {
  try {
    parseSeedAnswers(yaml, "test.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SeedAnswers, ParsesSeedsErrataAndValuesKeepingThePrintedText) {
  const SeedAnswers a = parseSeedAnswers(R"yaml(
seeds: {"000": "Robotics 2, 2022-09-09"}
errata:
  - {id: 7, seed: "000 ex. 3", scenarios: [mass_pulley_pid], where: "Routh table", says: "B + M, K_F", correct: "B + M, K_P"}
scenarios:
  rp_task_frame_fl:
    exercise: "One sentence."
    values:
      u0: {unit: "N m, N", printed: [629.8, -244.80], where: "eq. (9)", erratum: 7, note: "rounded"}
      R: {printed: [[1, 0], [0, 1]]}
      label: {printed: "0.5"}
      A: {unit: "m/s^2"}
)yaml",
                                         "test.yaml");
  EXPECT_EQ(a.seeds.at("000"), "Robotics 2, 2022-09-09");
  EXPECT_EQ(a.seedTitle("000 ex. 3"), "Robotics 2, 2022-09-09");
  EXPECT_EQ(a.seedTitle("009 ex. 1"), "");
  ASSERT_EQ(a.errata.size(), 1u);
  EXPECT_EQ(a.errata[0].id, 7);
  EXPECT_EQ(a.errata[0].scenarios, std::vector<std::string>{"mass_pulley_pid"});
  EXPECT_EQ(a.errata[0].says, "B + M, K_F");
  const ScenarioAnswers* s = a.findScenario("rp_task_frame_fl");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->exercise, "One sentence.");
  ASSERT_EQ(s->values.size(), 4u);
  EXPECT_EQ(s->values[0].key, "u0");  // the file's order, not alphabetical
  const ValueAnswer* u0 = s->find("u0");
  ASSERT_TRUE(u0 && u0->printed);
  EXPECT_EQ(u0->unit, "N m, N");
  ASSERT_EQ(u0->printed->components.size(), 2u);
  EXPECT_EQ(u0->printed->components[1].text, "-244.80");  // the decimals as printed
  EXPECT_TRUE(u0->printed->components[1].is_number);
  EXPECT_DOUBLE_EQ(u0->printed->components[1].value, -244.8);
  EXPECT_EQ(u0->printed->display, "(629.8, -244.80)");
  EXPECT_EQ(u0->erratum, 7);
  EXPECT_EQ(u0->note, "rounded");
  EXPECT_EQ(s->find("R")->printed->display, "((1, 0), (0, 1))");
  EXPECT_EQ(s->find("R")->printed->components.size(), 4u);
  EXPECT_FALSE(s->find("label")->printed->components[0].is_number) << "quoted: text";
  EXPECT_FALSE(s->find("A")->printed.has_value());
  EXPECT_EQ(s->find("missing"), nullptr);
}

TEST(SeedAnswers, RefusesUnknownKeysNamingTheFileTheLineAndTheValidKeys) {
  const std::string e = errorOf("scenarios:\n  x:\n    values:\n      u0: {unit: m, erratm: 3}\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'erratm'"), std::string::npos) << e;
  EXPECT_NE(e.find("erratum, note, printed, tol, unit, where"), std::string::npos) << e;
}

TEST(SeedAnswers, RefusesAValueNamingAnErratumThatIsNotListed) {
  const std::string e = errorOf(
      "errata:\n  - {id: 1, seed: s, where: w, says: s, correct: c}\n"
      "scenarios:\n  x:\n    values:\n      u0: {erratum: 2}\n");
  EXPECT_NE(e.find("erratum 2 is not in 'errata'"), std::string::npos) << e;
}

TEST(SeedAnswers, RefusesRepeatedOrIncompleteErrataAndBrokenYaml) {
  EXPECT_NE(errorOf("errata:\n  - {id: 1, seed: s, where: w, says: s, correct: c}\n"
                    "  - {id: 1, seed: s, where: w, says: s, correct: c}\n")
                .find("erratum 1 is listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf("errata:\n  - {id: 1, seed: s, where: w, says: s}\n").find("lacks 'correct'"), std::string::npos);
  EXPECT_NE(errorOf("errata:\n  - {id: x, seed: s, where: w, says: s, correct: c}\n").find("positive integer"),
            std::string::npos);
  EXPECT_NE(errorOf("seeds: [unclosed\n").find("test.yaml:"), std::string::npos);
}

// The numbered rows of docs/seed-errata.md's tables: | N | where | says | correct | evidence |.
// Cells are split at unescaped '|' (a Markdown "\|" is a pipe inside a cell); the evidence, last,
// may hold anything.
struct MdRow {
  int id;
  std::string where, says, correct;
  int line;
};

std::vector<MdRow> errataRows(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  std::vector<MdRow> rows;
  const std::regex numbered(R"(^\|\s*(\d+)\s*\|)");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!std::regex_search(line, numbered)) continue;
    std::vector<std::string> cells;
    std::string cur;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
        cur += '|';
        ++i;
      } else if (line[i] == '|') {
        cells.push_back(cur);
        cur.clear();
      } else {
        cur += line[i];
      }
    }
    for (auto& c : cells) {
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
    }
    EXPECT_GE(cells.size(), 5u) << file << ":" << n;
    if (cells.size() < 5) continue;
    rows.push_back({std::stoi(cells[0]), cells[1], cells[2], cells[3], n});
  }
  return rows;
}

// docs/seed-answers.yaml with each exercise's scenarios/<name>/seed_answers.yaml, as the source tree has them.
SeedAnswers sourceTreeAnswers() {
  std::vector<std::string> names;
  for (const auto& e : scenarios::scenarioCatalog()) names.push_back(e.name);
  return loadSeedAnswersTree(ROBOSIM_SOURCE_DIR, names);
}

TEST(SeedAnswersFile, HasEveryErratumOfSeedErrataMdVerbatimAndNoOther) {
  const SeedAnswers a = sourceTreeAnswers();
  const auto rows = errataRows(kDocs + "seed-errata.md");
  ASSERT_GE(rows.size(), 1u);
  std::set<int> md_ids;
  for (const auto& r : rows) {
    EXPECT_TRUE(md_ids.insert(r.id).second) << "seed-errata.md:" << r.line << ": erratum " << r.id << " twice";
    const Erratum* e = a.findErratum(r.id);
    if (!e) {
      ADD_FAILURE() << "seed-errata.md:" << r.line << ": erratum " << r.id << " is not in seed-answers.yaml";
      continue;
    }
    EXPECT_EQ(e->where, r.where) << "erratum " << r.id << " (seed-errata.md:" << r.line << ")";
    EXPECT_EQ(e->says, r.says) << "erratum " << r.id << " (seed-errata.md:" << r.line << ")";
    EXPECT_EQ(e->correct, r.correct) << "erratum " << r.id << " (seed-errata.md:" << r.line << ")";
  }
  for (const auto& e : a.errata) {
    EXPECT_TRUE(md_ids.count(e.id)) << "seed-answers.yaml: erratum " << e.id << " is not in seed-errata.md";
  }
}

TEST(SeedAnswersFile, NamesOnlyRegisteredScenariosAndListedErrata) {
  const SeedAnswers a = sourceTreeAnswers();  // throws on a missing erratum id
  std::set<std::string> names;
  for (const auto& e : scenarios::scenarioCatalog()) names.insert(e.name);
  ASSERT_FALSE(a.scenarios.empty());
  for (const auto& [name, s] : a.scenarios) {
    EXPECT_TRUE(names.count(name)) << "seed-answers.yaml: scenario '" << name << "' is not in the catalog";
    EXPECT_FALSE(s.exercise.empty()) << name << ": the exercise in one sentence";
    for (const auto& v : s.values) {
      if (v.erratum) {
        EXPECT_NE(a.findErratum(*v.erratum), nullptr) << name << "." << v.key;
      }
    }
  }
  for (const auto& e : a.errata) {
    EXPECT_FALSE(e.scenarios.empty()) << "erratum " << e.id;
    for (const auto& n : e.scenarios) EXPECT_TRUE(names.count(n)) << "erratum " << e.id << ": scenario '" << n << "'";
    EXPECT_FALSE(a.seedTitle(e.seed).empty()) << "erratum " << e.id << ": seed '" << e.seed << "' not in 'seeds'";
  }
}

// Each exercise's file is that exercise's section, indented under its name; blank lines stay blank.
TEST(SeedAnswers, AssemblyPutsEachExerciseUnderItsName) {
  const std::string doc = assembleSeedAnswers("seeds:\n  \"000\": \"Robotics 2\"\nerrata: []",
                                              {{"energy_decay", "exercise: \"e\"\n\nvalues:\n  T0:\n    unit: \"J\"\n"}});
  EXPECT_EQ(doc, "seeds:\n  \"000\": \"Robotics 2\"\nerrata: []\nscenarios:\n  energy_decay:\n    exercise: \"e\"\n\n"
                 "    values:\n      T0:\n        unit: \"J\"\n");
  const SeedAnswers a = parseSeedAnswers(doc, "assembled");
  ASSERT_NE(a.findScenario("energy_decay"), nullptr);
  EXPECT_EQ(a.findScenario("energy_decay")->exercise, "e");
  ASSERT_EQ(a.findScenario("energy_decay")->values.size(), 1u);
  EXPECT_EQ(a.findScenario("energy_decay")->values[0].unit, "J");
}

TEST(SeedAnswersFile, EveryExerciseHasItsPrintedAnswers) {
  for (const auto& e : scenarios::scenarioCatalog()) {
    EXPECT_TRUE(std::filesystem::exists(std::string(ROBOSIM_SOURCE_DIR) + "/scenarios/" + e.name + "/seed_answers.yaml")) << e.name;
  }
}

TEST(SeedAnswersFile, IsTheOneCompiledIn) {
  const SeedAnswers file = sourceTreeAnswers();
  const SeedAnswers& built = embeddedSeedAnswers();
  EXPECT_EQ(built.errata.size(), file.errata.size());
  ASSERT_EQ(built.scenarios.size(), file.scenarios.size());
  for (const auto& [name, s] : file.scenarios) {
    const ScenarioAnswers* b = built.findScenario(name);
    ASSERT_NE(b, nullptr) << name;
    EXPECT_EQ(b->exercise, s.exercise) << name;
    ASSERT_EQ(b->values.size(), s.values.size()) << name;
    for (size_t i = 0; i < s.values.size(); ++i) EXPECT_EQ(b->values[i].key, s.values[i].key) << name;
  }
}

}  // namespace
}  // namespace robosim::report
