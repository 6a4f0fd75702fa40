// The seeds' printed answers (scenarios/<name>/seed_answers.yaml) and the errata (docs/seed-answers.yaml), parsed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace robosim::report {

// One component of a printed answer, as the seed writes it: the text is kept because its decimals
// set the rounding tolerance of the comparison ("629.8" is 629.75..629.85).
struct PrintedScalar {
  std::string text;  // the YAML scalar's text, e.g. "629.8", "-244.80", "true", "bang-bang"
  bool is_number = false;
  double value = 0;  // when is_number
  bool missing = false;  // YAML null: the seed prints no figure for this component
};

// A printed answer: a scalar or a (nested) list, flattened in order for the comparison.
struct PrintedAnswer {
  std::vector<PrintedScalar> components;
  std::string display;  // as a reader sees it: "629.8" or "(629.8, -244.8)"
  // Agreement within this absolute tolerance instead of the printed decimals' rounding (a value
  // the run samples on its dt grid, e.g. a peak between two rows): the yaml's `tol`, its note says why.
  std::optional<double> tol;
};

// One named value of a scenario's summary.json, as its seed_answers.yaml describes it.
struct ValueAnswer {
  std::string key;   // the key in summary.json's "values"
  std::string unit;  // e.g. "N m, N"; "" when the file gives none
  std::optional<PrintedAnswer> printed;
  std::string where;  // where the seed prints it, e.g. "eq. (9)"
  std::optional<int> erratum;  // the erratum that explains a difference
  std::string note;
};

struct ScenarioAnswers {
  std::string exercise;  // the exercise in one sentence
  std::string robot;     // optional: the robot, when summary.json does not say
  std::vector<ValueAnswer> values;  // in the file's order
  const ValueAnswer* find(const std::string& key) const;
};

// One numbered row of docs/seed-errata.md's tables, its cells verbatim.
struct Erratum {
  int id = 0;
  std::string seed;  // "000 ex. 2"
  std::vector<std::string> scenarios;
  std::string where, says, correct;
};

struct SeedAnswers {
  std::map<std::string, std::string> seeds;  // seed file number -> its exam: "000" -> "Robotics 2, 2022-09-09"
  std::vector<Erratum> errata;               // in the file's order
  std::map<std::string, ScenarioAnswers> scenarios;
  const Erratum* findErratum(int id) const;
  const ScenarioAnswers* findScenario(const std::string& name) const;
  // The exam of a seed exercise "000 ex. 2" ("" when unknown).
  std::string seedTitle(const std::string& seed_exercise) const;
};

// Throws std::runtime_error naming `source`, the line and what is wrong (unknown keys included, so a
// misspelt 'erratum' does not pass silently); every erratum a value names must exist.
SeedAnswers parseSeedAnswers(const std::string& yaml_text, const std::string& source);
SeedAnswers loadSeedAnswers(const std::filesystem::path& file);

// One exercise's printed answers as its folder keeps them (scenarios/<name>/seed_answers.yaml).
struct ScenarioAnswersText {
  std::string name;
  std::string yaml;
};
// The one document the parser reads: `errata_yaml` (docs/seed-answers.yaml: the seeds, the errata),
// then "scenarios:" with each exercise's text under its name, indented.
std::string assembleSeedAnswers(const std::string& errata_yaml, const std::vector<ScenarioAnswersText>& scenarios);
// The same from a source tree: ROOT/docs/seed-answers.yaml and ROOT/scenarios/<name>/seed_answers.yaml
// for each of `names` that has one, in that order.
SeedAnswers loadSeedAnswersTree(const std::filesystem::path& root, const std::vector<std::string>& names);
// The seed answers as they were when the binary was built (the embedded files, assembled).
const SeedAnswers& embeddedSeedAnswers();

}  // namespace robosim::report
