#include "sweep/log_metrics.h"

#include <algorithm>
#include <cmath>
#include <regex>

#include "scenarios/params.h"

namespace robosim::sweep {

using scenarios::ParamError;

LogMetric parseMetric(const std::string& text) {
  static const std::regex form(R"(([A-Za-z_][A-Za-z0-9_]*)=([a-z_]+)\(\s*([A-Za-z_][A-Za-z0-9_]*)\s*(,\s*([^)]*))?\))");
  std::smatch m;
  const std::string arg = "--metric " + text;
  if (!std::regex_match(text, m, form)) {
    throw ParamError(arg + ": expected NAME=FUNC(COLUMN) or NAME=settling_time(COLUMN,FRACTION), FUNC one of final, max, "
                           "min, max_abs, rms, overshoot, settling_time");
  }
  LogMetric metric;
  metric.name = m[1].str();
  metric.column = m[3].str();
  metric.text = text;
  const std::string func = m[2].str();
  static const std::vector<std::pair<std::string, LogMetric::Kind>> kinds = {
      {"final", LogMetric::Kind::kFinal},         {"max", LogMetric::Kind::kMax},
      {"min", LogMetric::Kind::kMin},             {"max_abs", LogMetric::Kind::kMaxAbs},
      {"rms", LogMetric::Kind::kRms},             {"overshoot", LogMetric::Kind::kOvershoot},
      {"settling_time", LogMetric::Kind::kSettlingTime}};
  const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.first == func; });
  if (it == kinds.end()) {
    throw ParamError(arg + ": unknown function '" + func + "' (final, max, min, max_abs, rms, overshoot, settling_time)");
  }
  metric.kind = it->second;
  if (m[5].matched) {
    if (metric.kind != LogMetric::Kind::kSettlingTime) throw ParamError(arg + ": " + func + "() takes the column alone");
    double f = 0;
    const std::string token = m[5].str();
    if (const char* problem = core::numberProblem(token, f)) throw ParamError(arg + ": '" + token + "' " + problem);
    if (!(f > 0 && f < 1)) throw ParamError(arg + ": the settling band is a fraction in (0, 1), got " + token);
    metric.fraction = f;
  }
  return metric;
}

double evaluateMetric(const scenarios::Run& run, const LogMetric& metric) {
  const sim::Recorder& log = run.log();
  if (!log.hasColumn(metric.column)) {
    throw ParamError("--metric " + metric.text + ": the log has no column '" + metric.column + "'");
  }
  const auto [begin, end] = run.rowsOf(run.trials() - 1);
  if (begin == end) return NAN;
  const size_t col = log.column(metric.column), t_col = log.column("t");
  const double x0 = log.at(begin, col), xf = log.at(end - 1, col);
  double acc = metric.kind == LogMetric::Kind::kMin ? INFINITY : metric.kind == LogMetric::Kind::kMax ? -INFINITY : 0;
  switch (metric.kind) {
    case LogMetric::Kind::kFinal:
      return xf;
    case LogMetric::Kind::kMax:
      for (size_t r = begin; r < end; ++r) acc = std::max(acc, log.at(r, col));
      return acc;
    case LogMetric::Kind::kMin:
      for (size_t r = begin; r < end; ++r) acc = std::min(acc, log.at(r, col));
      return acc;
    case LogMetric::Kind::kMaxAbs:
      for (size_t r = begin; r < end; ++r) acc = std::max(acc, std::abs(log.at(r, col)));
      return acc;
    case LogMetric::Kind::kRms:
      for (size_t r = begin; r < end; ++r) acc += log.at(r, col) * log.at(r, col);
      return std::sqrt(acc / static_cast<double>(end - begin));
    case LogMetric::Kind::kOvershoot: {
      const double change = xf - x0;
      if (change == 0 || !std::isfinite(change)) return NAN;
      for (size_t r = begin; r < end; ++r) acc = std::max(acc, (log.at(r, col) - xf) * (change > 0 ? 1 : -1));
      return acc / std::abs(change);
    }
    case LogMetric::Kind::kSettlingTime: {
      const double band = metric.fraction * std::abs(xf - x0);
      if (!std::isfinite(band)) return NAN;
      // The last row outside the band; settled from the next one on.
      for (size_t r = end; r-- > begin;) {
        if (std::abs(log.at(r, col) - xf) > band) return r + 1 < end ? log.at(r + 1, t_col) : NAN;
      }
      return log.at(begin, t_col);
    }
  }
  return NAN;
}

std::string missingMetricColumns(const std::vector<LogMetric>& metrics, const std::vector<std::string>& columns) {
  std::string missing;
  for (const auto& m : metrics) {
    if (std::find(columns.begin(), columns.end(), m.column) != columns.end()) continue;
    missing += (missing.empty() ? "" : "; ") + std::string("--metric ") + m.text + ": the scenario's log has no column '" +
               m.column + "'";
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
    missing += " (its columns: " + list + ")";
  }
  return missing;
}

}  // namespace robosim::sweep
