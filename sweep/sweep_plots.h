// The sweep's plots (tools/sweep --plot VALUE, into OUT/plots/): a value against the one swept key
// (points for random samples), a heatmap of it over two grid keys; and always, for a grid of one or
// two keys, the pass/fail map of the runs (status ok or not) over the grid.
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_spec.h"
#include "sweep/sweep_table.h"

namespace robosim::sweep {

// Throws scenarios::ParamError for a value the table has no column of, or a sweep whose shape has no
// plot (more than two keys, a heatmap over random keys); std::runtime_error for a file that cannot be
// written. Returns the files written, relative to `dir`.
// `boundary` (--boundary VALUE, optional): a column whose zero level is drawn over the heatmaps.
// --boundary VALUE or VALUE=LEVEL -> (the column, the level: 0 by default). Throws ParamError.
struct Boundary {
  std::string column, level_text = "0";
  double level = 0;
};
Boundary parseBoundary(const std::string& text);

std::vector<std::string> writeSweepPlots(const SweepSpec& spec, const SweepTable& table, const std::vector<std::string>& values,
                                         const std::string& scenario, const std::string& dir, const std::string& boundary = "");

}  // namespace robosim::sweep
