#include "sweep/answer_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "report/seed_answers.h"

namespace robosim::sweep {

namespace {

// Parameters of the run itself, not of the exercise's data.
const std::set<std::string> kRunSettings = {"model", "controller_model", "integrator", "timing", "control_period", "velocity"};

std::string fixed4(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return std::string(buf) == "-0.0000" ? "0.0000" : buf;
}

std::string shortNumber(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

std::string withUnit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

// A parameter's unit, for a swept column "C0[1]" too.
std::string paramUnit(const scenarios::ParamSet& params, const std::string& column) {
  const std::string key = column.substr(0, column.find('['));
  for (const auto& s : params.specs()) {
    if (s.key == key) return s.unit == "-" ? "" : s.unit;
  }
  return "";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> askedValues(const std::string& scenario) {
  std::vector<std::pair<std::string, std::string>> out;
  const report::ScenarioAnswers* answers = report::embeddedSeedAnswers().findScenario(scenario);
  if (!answers) return out;
  for (const auto& v : answers->values) {
    if (v.printed) out.emplace_back(v.key, v.unit);
  }
  return out;
}

// "Common to every variant: key = value unit; ...": the parameters no variant changes (a vector's
// swept components by their column's name: q0 = (0, q0[1])).
static std::string commonSettings(const scenarios::ParamSet& params, const std::vector<std::string>& swept) {
  std::ostringstream os;
  os << "Common to every variant:";
  bool first = true;
  for (const auto& s : params.specs()) {
    if (kRunSettings.count(s.key)) continue;
    if (std::any_of(swept.begin(), swept.end(), [&](const std::string& c) { return c == s.key; })) continue;
    std::string value;
    if (s.kind == scenarios::ParamSpec::Kind::kNumber || s.kind == scenarios::ParamSpec::Kind::kVector) {
      // A vector's swept components by their column's name: q0 = (0, q0[1]).
      const auto& v = params.numbers(s.key);
      size_t swept_components = 0;
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string column = s.key + "[" + std::to_string(i) + "]";
        const bool is_swept = std::find(swept.begin(), swept.end(), column) != swept.end();
        swept_components += is_swept ? 1 : 0;
        value += (i ? ", " : "") + (is_swept ? column : shortNumber(v[i]));
      }
      if (swept_components == v.size()) continue;  // all in the data table
      if (v.size() > 1) value = "(" + value + ")";
    } else {
      value = params.text(s.key);
    }
    const std::string unit = s.unit == "-" ? "" : s.unit;
    os << (first ? " " : "; ") << s.key << " = " << value << (unit.empty() ? "" : " " + unit);
    first = false;
  }
  return os.str();
}

std::string answerSheetMarkdown(const AnswerSheetInput& in, const SweepSpec& spec, const SweepTable& table,
                                const scenarios::ParamSet& params) {
  const std::vector<std::string> columns = table.columns();
  // Each answer's columns: the value itself, or its components "name[0]", "name[1]", ...
  std::vector<std::vector<std::string>> answer_columns;
  for (const auto& a : in.answers) {
    std::vector<std::string> cols;
    for (const auto& c : columns) {
      if (c == a || c.rfind(a + "[", 0) == 0) cols.push_back(c);
    }
    if (cols.empty()) {
      // The value columns: after index and the swept ones, before the 7 of the tail (passed ... wall_s).
      std::string have;
      for (size_t i = 1 + sweptColumns(spec).size(); i + 7 < columns.size(); ++i) have += (have.empty() ? "" : ", ") + columns[i];
      throw scenarios::ParamError("--answer " + a + ": the runs have no value '" + a + "' (they have: " + have + ")");
    }
    answer_columns.push_back(cols);
  }
  const std::vector<std::string> swept = sweptColumns(spec);
  const std::vector<long> indices = table.indices();
  const std::vector<std::string> status = table.cells("status"), error = table.cells("error"),
                                 failed = table.cells("failed_checks"), passed = table.cells("passed");
  std::vector<std::vector<std::string>> swept_cells, answer_cells;
  for (const auto& c : swept) swept_cells.push_back(table.cells(c));
  for (const auto& cols : answer_columns) {
    for (const auto& c : cols) answer_cells.push_back(table.cells(c));
  }

  std::ostringstream data, answers, left_out;
  data << "| Variant | run |";
  std::string data_sep = "|---|---|";
  for (const auto& c : swept) {
    data << " " << markdownCell(withUnit(c, paramUnit(params, c))) << " |";
    data_sep += "---|";
  }
  data << "\n" << data_sep << "\n";
  answers << "| Variant |";
  std::string sep = "|---|";
  for (size_t i = 0; i < in.answers.size(); ++i) {
    answers << " " << markdownCell(withUnit(in.answers[i], in.answer_units[i])) << " |";
    sep += "---|";
  }
  answers << "\n" << sep << "\n";
  long kept = 0, dropped = 0;
  for (size_t r = 0; r < indices.size(); ++r) {
    if (status[r] != "ok") {
      ++dropped;
      left_out << "- run " << indices[r] << ": " << status[r];
      if (!failed[r].empty()) left_out << " (failed: " << failed[r] << ")";
      if (!error[r].empty()) left_out << " — " << markdownCell(error[r]);
      left_out << "\n";
      continue;
    }
    ++kept;
    data << "| " << kept << " | " << indices[r] << " |";
    for (const auto& cells : swept_cells) {
      double v = 0;
      data << " " << (scenarios::parseNumber(cells[r], v) ? shortNumber(v) : cells[r]) << " |";
    }
    data << "\n";
    answers << "| " << kept << " |";
    size_t k = 0;
    for (const auto& cols : answer_columns) {
      std::string shown;
      for (size_t j = 0; j < cols.size(); ++j, ++k) {
        double v = 0;
        const std::string& cell = answer_cells[k][r];
        shown += (j ? ", " : "") + (scenarios::parseNumber(cell, v) ? fixed4(v) : cell);
      }
      answers << " " << (cols.size() > 1 ? "(" + shown + ")" : shown) << " |";
    }
    answers << "\n";
  }

  std::ostringstream os;
  os << "# " << in.scenario << ": " << kept << " variants with verified answers\n\n";
  if (!in.exercise.empty()) {
    os << "The exercise" << (in.seed_exercise.empty() ? "" : " (seed " + in.seed_exercise + ")")
       << ", as the seed states it with its own numbers — each variant replaces the data of the first table:\n\n> "
       << in.exercise << "\n\n";
  }
  os << commonSettings(params, swept);
  os << ".\n\n## Data\n\n" << data.str() << "\n## Answers\n\n" << answers.str() << "\n";
  os << "Each answer is its run's own value (summary.json `values`, printed to 4 decimals). A variant is kept only when "
        "every check of its run passed — the checks compare the simulated plant with the exercise's derivation written "
        "independently of the simulator — so every answer above is verified; `run` is its row in sweep.csv.\n";
  if (dropped > 0) {
    os << "\nLeft out: " << dropped << " variant" << (dropped == 1 ? "" : "s") << " whose run did not pass:\n\n" << left_out.str();
  }
  os << "\nMade by robosim " << ROBOSIM_VERSION;
  if (!in.command.empty()) os << ": `" << in.command << "`";
  os << ".\n";
  return os.str();
}

}  // namespace robosim::sweep
