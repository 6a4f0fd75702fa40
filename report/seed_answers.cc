#include "report/seed_answers.h"

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/bounded_file.h"
#include "report/embedded_files.h"

namespace robosim::report {
namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& what) {
  const YAML::Mark m = at.Mark();
  const std::string line = m.line >= 0 ? ":" + std::to_string(m.line + 1) : "";
  throw std::runtime_error(source + line + ": " + what);
}

void requireKeys(const std::string& source, const YAML::Node& map, const std::string& what,
                 const std::set<std::string>& allowed) {
  if (!map.IsMap()) fail(source, map, what + " must be a mapping");
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(source, kv.first, "unknown key '" + key + "' in " + what + " (keys: " + list + ")");
    }
  }
}

std::string text(const std::string& source, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(source, node, what + " must be a string");
  return node.Scalar();
}

int integer(const std::string& source, const YAML::Node& node, const std::string& what) {
  const std::string s = text(source, node, what);
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v <= 0) fail(source, node, what + " must be a positive integer, got '" + s + "'");
  return static_cast<int>(v);
}

// A plain (unquoted) scalar that reads entirely as a number is a number; quoted text stays text.
PrintedScalar scalar(const YAML::Node& node) {
  PrintedScalar p;
  p.text = node.Scalar();
  if (node.Tag() == "!") return p;  // quoted
  char* end = nullptr;
  const double v = std::strtod(p.text.c_str(), &end);
  if (!p.text.empty() && *end == '\0') {
    p.is_number = true;
    p.value = v;
  }
  return p;
}

std::string flatten(const std::string& source, const YAML::Node& node, std::vector<PrintedScalar>& out) {
  if (node.IsNull()) {
    PrintedScalar p;
    p.text = "-";
    p.missing = true;
    out.push_back(p);
    return p.text;
  }
  if (node.IsScalar()) {
    out.push_back(scalar(node));
    return out.back().text;
  }
  if (!node.IsSequence() || node.size() == 0) fail(source, node, "'printed' must be a scalar or a non-empty list");
  std::string display = "(";
  for (std::size_t i = 0; i < node.size(); ++i) display += (i ? ", " : "") + flatten(source, node[i], out);
  return display + ")";
}

ValueAnswer value(const std::string& source, const std::string& key, const YAML::Node& node) {
  const std::string what = "value '" + key + "'";
  requireKeys(source, node, what, {"unit", "printed", "tol", "where", "erratum", "note"});
  ValueAnswer v;
  v.key = key;
  if (node["unit"]) v.unit = text(source, node["unit"], what + ": unit");
  if (node["printed"]) {
    PrintedAnswer p;
    p.display = flatten(source, node["printed"], p.components);
    if (node["tol"]) {
      const std::string t = text(source, node["tol"], what + ": tol");
      char* end = nullptr;
      const double tol = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0' || !(tol > 0)) fail(source, node["tol"], what + ": tol must be a number > 0, got '" + t + "'");
      p.tol = tol;
    }
    v.printed = p;
  }
  if (node["where"]) v.where = text(source, node["where"], what + ": where");
  if (node["erratum"]) v.erratum = integer(source, node["erratum"], what + ": erratum");
  if (node["note"]) v.note = text(source, node["note"], what + ": note");
  return v;
}

}  // namespace

const ValueAnswer* ScenarioAnswers::find(const std::string& key) const {
  for (const auto& v : values) {
    if (v.key == key) return &v;
  }
  return nullptr;
}

const Erratum* SeedAnswers::findErratum(int id) const {
  for (const auto& e : errata) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

const ScenarioAnswers* SeedAnswers::findScenario(const std::string& name) const {
  const auto it = scenarios.find(name);
  return it == scenarios.end() ? nullptr : &it->second;
}

std::string SeedAnswers::seedTitle(const std::string& seed_exercise) const {
  const auto it = seeds.find(seed_exercise.substr(0, seed_exercise.find(' ')));
  return it == seeds.end() ? "" : it->second;
}

SeedAnswers parseSeedAnswers(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  requireKeys(source, root, "the file", {"seeds", "errata", "scenarios"});
  SeedAnswers a;
  if (const auto seeds = root["seeds"]) {
    if (!seeds.IsMap()) fail(source, seeds, "'seeds' must map seed numbers to exams");
    for (const auto& kv : seeds) a.seeds[kv.first.Scalar()] = text(source, kv.second, "seed " + kv.first.Scalar());
  }
  if (const auto errata = root["errata"]) {
    if (!errata.IsSequence()) fail(source, errata, "'errata' must be a list");
    for (const auto& node : errata) {
      requireKeys(source, node, "an erratum", {"id", "seed", "scenarios", "where", "says", "correct"});
      for (const char* k : {"id", "seed", "where", "says", "correct"}) {
        if (!node[k]) fail(source, node, std::string("an erratum lacks '") + k + "'");
      }
      Erratum e;
      e.id = integer(source, node["id"], "erratum id");
      if (a.findErratum(e.id)) fail(source, node, "erratum " + std::to_string(e.id) + " is listed twice");
      const std::string what = "erratum " + std::to_string(e.id);
      e.seed = text(source, node["seed"], what + ": seed");
      if (const auto s = node["scenarios"]) {
        if (!s.IsSequence()) fail(source, s, what + ": scenarios must be a list");
        for (const auto& n : s) e.scenarios.push_back(text(source, n, what + ": scenario"));
      }
      e.where = text(source, node["where"], what + ": where");
      e.says = text(source, node["says"], what + ": says");
      e.correct = text(source, node["correct"], what + ": correct");
      a.errata.push_back(e);
    }
  }
  if (const auto scenarios = root["scenarios"]) {
    if (!scenarios.IsMap()) fail(source, scenarios, "'scenarios' must map scenario names to entries");
    for (const auto& kv : scenarios) {
      const std::string name = kv.first.Scalar();
      const std::string what = "scenario '" + name + "'";
      requireKeys(source, kv.second, what, {"exercise", "robot", "values"});
      ScenarioAnswers s;
      if (kv.second["exercise"]) s.exercise = text(source, kv.second["exercise"], what + ": exercise");
      if (kv.second["robot"]) s.robot = text(source, kv.second["robot"], what + ": robot");
      if (const auto values = kv.second["values"]) {
        if (!values.IsMap()) fail(source, values, what + ": 'values' must map value keys to entries");
        for (const auto& v : values) {
          s.values.push_back(value(source, v.first.Scalar(), v.second));
          const auto& added = s.values.back();
          if (added.erratum && !a.findErratum(*added.erratum)) {
            fail(source, v.second, what + ", value '" + added.key + "': erratum " + std::to_string(*added.erratum) +
                                       " is not in 'errata'");
          }
        }
      }
      a.scenarios[name] = std::move(s);
    }
  }
  return a;
}

namespace {
// An answer sheet is a few KB of YAML.
constexpr std::size_t kMaxAnswersBytes = 1 << 20;

std::string readText(const std::filesystem::path& file) {
  try {
    return core::readBoundedFile(file.string(), kMaxAnswersBytes);
  } catch (const core::FileReadError& e) {
    throw std::runtime_error(file.string() + ": cannot be read: " + e.what());
  }
}
}  // namespace

SeedAnswers loadSeedAnswers(const std::filesystem::path& file) { return parseSeedAnswers(readText(file), file.string()); }

std::string assembleSeedAnswers(const std::string& errata_yaml, const std::vector<ScenarioAnswersText>& scenarios) {
  std::string doc = errata_yaml;
  if (!doc.empty() && doc.back() != '\n') doc += '\n';
  if (scenarios.empty()) return doc;
  doc += "scenarios:\n";
  for (const auto& s : scenarios) {
    doc += "  " + s.name + ":\n";
    std::istringstream lines(s.yaml);
    for (std::string line; std::getline(lines, line);) {
      doc += line.empty() ? "\n" : "    " + line + "\n";
    }
  }
  return doc;
}

SeedAnswers loadSeedAnswersTree(const std::filesystem::path& root, const std::vector<std::string>& names) {
  const auto errata = root / "docs" / "seed-answers.yaml";
  std::vector<ScenarioAnswersText> scenarios;
  for (const auto& name : names) {
    const auto file = root / "scenarios" / name / "seed_answers.yaml";
    if (std::filesystem::exists(file)) scenarios.push_back({name, readText(file)});
  }
  return parseSeedAnswers(assembleSeedAnswers(readText(errata), scenarios),
                          errata.string() + " with scenarios/<name>/seed_answers.yaml");
}

const SeedAnswers& embeddedSeedAnswers() {
  static const SeedAnswers answers = [] {
    std::vector<ScenarioAnswersText> scenarios;
    for (int i = 0; i < embedded::kScenarioAnswersCount; ++i) {
      scenarios.push_back({embedded::kScenarioAnswersNames[i], embedded::kScenarioAnswersYaml[i]});
    }
    return parseSeedAnswers(assembleSeedAnswers(embedded::kSeedAnswersYaml, scenarios),
                            std::string(embedded::kSeedAnswersSource) + " with scenarios/<name>/seed_answers.yaml");
  }();
  return answers;
}

}  // namespace robosim::report
