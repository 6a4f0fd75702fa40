// The scenario binary's watchdog: the documented signals (and --timeout) end every run within two
// seconds, whatever a controller plug-in's code is doing. The run's configure-and-simulate stage
// works on a thread of its own, holding the plug-in gate (controllers/plugin_gate.h). When a stop is
// asked for and that thread has not finished `grace` later — a plug-in inside a call that never
// returns — the watchdog freezes the run at the gate (between two of its steps: the log's rows whole)
// and hands it to `take_over`, which writes it as interrupted; the process then ends with its code.
#pragma once

#include <chrono>
#include <functional>

namespace robosim::app {

struct Watch {
  std::function<bool()> stop_requested;  // polled every 20 ms: a signal came, or the time ran out
  std::function<int()> take_over;        // the frozen run's outputs; returns the exit code
  std::function<int()> abandon;          // a run that cannot be frozen (stuck outside a plug-in call, e.g. in
                                         // a plug-in's static initializer while loading): returns the exit code
  std::chrono::milliseconds grace{1500};
  // false: the work is not one run on one thread (a sweep's pool): no gate, and take_over is called
  // once the grace has passed, for whatever of the work is finished.
  bool freeze = true;
};

// Runs `work` on a worker thread and waits for it. Returns normally when it finished; otherwise the
// process ends (std::_Exit) with take_over()'s or abandon()'s code, the worker left frozen.
void runWatched(const std::function<void()>& work, const Watch& watch);

}  // namespace robosim::app
