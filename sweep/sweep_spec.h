// What a sweep varies (tools/sweep: --grid, --random, --samples, --seed) and the runs that makes:
// the Cartesian product of the grid axes, each point run --samples times with the random keys drawn
// anew (or once, without --random). A random draw is a function of the seed and the run's index
// alone, never of the order in which runs are made or which worker makes them, so a sweep's rows are
// the same for any --jobs and any number of MPI ranks.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/params.h"

namespace robosim::sweep {

// A parameter or one component of a vector parameter: "KP", "q0[1]".
struct SweptKey {
  std::string key;
  int component = -1;  // -1: the whole (number) parameter
  std::string column() const { return component < 0 ? key : key + "[" + std::to_string(component) + "]"; }
};

// --grid KEY=a:b:n (n values from a to b, both included) or KEY=v1,v2,...
struct GridAxis {
  SweptKey target;
  std::vector<double> values;
  std::string text;  // as given
};

// --random KEY=uniform(a,b) | normal(mu,sigma) | choice(v1,v2,...)
struct RandomAxis {
  enum class Kind { kUniform, kNormal, kChoice };
  SweptKey target;
  Kind kind = Kind::kUniform;
  double a = 0, b = 0;          // uniform: [a, b); normal: mu, sigma
  std::vector<double> choices;  // choice
  std::string text;
};

struct SweepSpec {
  std::vector<GridAxis> grid;
  std::vector<RandomAxis> random;
  long samples = 1;    // runs per grid point (--samples; only with --random)
  uint64_t seed = 0;   // --seed
  int decimals = -1;   // --decimals: each random draw rounded to this many decimal places (-1: not rounded)
};

// Throw scenarios::ParamError naming the argument and what is wrong with it.
GridAxis parseGrid(const std::string& text);
RandomAxis parseRandom(const std::string& text);

// One run of the sweep: its index (0-based, the row's order in sweep.csv) and the values it sets.
struct RunPoint {
  long index = 0;
  std::vector<std::pair<SweptKey, double>> values;  // grid axes first, then random keys
};

// The runs' count (grid points x samples); throws ParamError above `limit`.
long runCount(const SweepSpec& spec, long limit);
// Run `index` of the sweep (0 <= index < runCount).
RunPoint runPoint(const SweepSpec& spec, long index);
// The swept columns, in RunPoint::values order.
std::vector<std::string> sweptColumns(const SweepSpec& spec);

// Sets the point's values in `params` (a component into the vector's current value). Throws
// ParamError when a key is unknown, not a number (or not a vector with that component), or a value
// is out of its range.
void applyPoint(const RunPoint& point, scenarios::ParamSet& params);

}  // namespace robosim::sweep
