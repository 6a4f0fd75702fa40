// Exam variants of one exercise with their answers (tools/sweep --answers NAME): a Markdown sheet a
// teacher can hand out — each variant's data (the swept values, every other parameter listed once)
// and its answers (values of its run's summary), where a variant is kept only when every check of
// its run passed, i.e. each answer agrees with the exercise's independent derivation. The variants
// whose runs failed are left out and listed with their status and reason.
#pragma once

#include <string>
#include <vector>

#include "scenarios/params.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_table.h"

namespace robosim::sweep {

struct AnswerSheetInput {
  std::string scenario, seed_exercise;   // "planar2r_circle", "004 ex. 3"
  std::string exercise;                  // the exercise in one sentence ("" when none is recorded)
  std::vector<std::string> answers;      // values of the runs' summaries, in the sheet's order
  std::vector<std::string> answer_units; // one per answer ("" when none is known)
  std::string command;                   // the sweep's command line, for the record
};

// The values the seed prints an answer for (its seed_answers.yaml entries with `printed`), in that
// file's order, with their units: what the exercise asks. Empty when the scenario has no such file.
std::vector<std::pair<std::string, std::string>> askedValues(const std::string& scenario);

// The sheet. `params` are every run's parameters before the sweep's values (those not swept are
// listed once); `table` the finished sweep. Throws scenarios::ParamError for an answer the table has
// no column of (naming the values it has).
std::string answerSheetMarkdown(const AnswerSheetInput& in, const SweepSpec& spec, const SweepTable& table,
                                const scenarios::ParamSet& params);

}  // namespace robosim::sweep
