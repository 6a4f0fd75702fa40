// Figures of a run's log that its summary does not hold (tools/sweep --metric NAME=FUNC(COLUMN[,ARG])):
// the settling time or overshoot of an error, a column's peak or final value. Each is computed in the
// sweep's process from the run's whole log (every step, not log.csv's stride), over its last trial,
// and becomes a column NAME of sweep.csv beside the summary's values.
#pragma once

#include <string>
#include <vector>

#include "scenarios/run.h"

namespace robosim::sweep {

struct LogMetric {
  enum class Kind { kFinal, kMax, kMin, kMaxAbs, kRms, kOvershoot, kSettlingTime };
  std::string name;    // the sweep.csv column
  Kind kind = Kind::kFinal;
  std::string column;  // the log column it reads
  double fraction = 0.02;  // settling_time's band, a fraction of the column's total change
  std::string text;        // as given
};

// "NAME=FUNC(COLUMN)" or "NAME=settling_time(COLUMN,FRACTION)"; FUNC one of final, max, min, max_abs,
// rms, overshoot, settling_time. Throws scenarios::ParamError naming what is wrong.
LogMetric parseMetric(const std::string& text);

// The metric of `run`'s last trial (NaN when the trial has no rows or the value is undefined: an
// overshoot of a column that does not move). Throws scenarios::ParamError for a column the log lacks.
//   final: the last row's value; max, min, max_abs, rms: over the trial's rows.
//   overshoot: how far the column goes past its final value x_f, away from where it started x_0, as a
//     fraction of |x_f - x_0|: max over t of (x(t) - x_f) sign(x_f - x_0) / |x_f - x_0|, 0 when it never does.
//   settling_time: the time within the trial after which |x(t) - x_f| stays below FRACTION |x_f - x_0|
//     (default 0.02): the run must be long enough for the column to have settled at x_f.
double evaluateMetric(const scenarios::Run& run, const LogMetric& metric);

// The metrics' columns that `columns` (a prepared run's log and derived columns) lacks, as one message,
// or "" when every column is there.
std::string missingMetricColumns(const std::vector<LogMetric>& metrics, const std::vector<std::string>& columns);

}  // namespace robosim::sweep
