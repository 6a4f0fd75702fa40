// The growth rate of a logged signal's envelope: how an error grows or decays, measured from
// the simulation alone (no model of the loop).
#pragma once

#include <vector>

namespace robosim::scenarios {

// Least-squares slope [1/s] of ln(max |e| per window) over `windows` equal windows of
// [t_from, t_end]: about the largest real part among the loop's poles once the slowest mode
// dominates. NaN if fewer than two windows hold a non-zero maximum.
double envelopeRate(const std::vector<double>& t_s, const std::vector<double>& e, double t_from, int windows = 8);

}  // namespace robosim::scenarios
