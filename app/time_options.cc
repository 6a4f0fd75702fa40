#include "app/time_options.h"

#include <cmath>
#include <cstdio>

#include "scenarios/params.h"

namespace robosim::app {

namespace {
std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}
}  // namespace

double timeOption(const std::string& name, const std::string& text, double def) {
  if (text.empty()) return def;
  double v = 0;
  if (const char* problem = scenarios::numberProblem(text, v)) {
    throw scenarios::ParamError(name + " must be a number of seconds: '" + text + "' " + problem);
  }
  if (!std::isfinite(v) || !(v > 0)) throw scenarios::ParamError(name + " must be a finite number > 0 s, got " + text);
  return v;
}

void checkDurationAndStep(double duration, double dt) {
  if (dt > duration) {
    throw scenarios::ParamError("--dt (" + format("%g", dt) + " s) exceeds --duration (" + format("%g", duration) + " s)");
  }
  const double steps = duration / dt;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps) {
    // Enough digits that the message shows the fraction (0.0100000001 s: 10.0000001 steps).
    throw scenarios::ParamError("--duration (" + format("%.12g", duration) + " s) must be a whole multiple of --dt (" +
                                format("%.12g", dt) + " s): " + format("%.12g", steps) + " steps");
  }
}

}  // namespace robosim::app
