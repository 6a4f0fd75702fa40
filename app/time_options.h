// --duration and --dt as every command that runs a scenario reads them (the scenario binaries and
// tools/sweep): a finite number of seconds > 0, the step no longer than the trial and the trial a
// whole number of steps. Throws scenarios::ParamError (exit 2) naming the option.
#pragma once

#include <string>

namespace robosim::app {

// `text` as seconds, or `def` when it is empty.
double timeOption(const std::string& name, const std::string& text, double def);
// The trial a whole multiple of the step, the step no longer than it.
void checkDurationAndStep(double duration_s, double dt_s);

}  // namespace robosim::app
