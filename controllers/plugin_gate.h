// The gate between a run and a controller plug-in's own code, so that a watchdog can end a run whose
// plug-in never returns (an endless loop in compute()) and still write it whole, up to its last
// finished step (app/run_watchdog.h).
//
// The thread that runs the simulation holds the gate (HeldGate) all the time except while a plug-in's
// code runs: GuardedController steps out of it (OutsideGate) around every call into the plug-in. A
// watchdog that takes the gate (PluginGate::freeze) therefore finds the run between its own steps —
// every log row whole, every counter settled — and keeps it there for good: when the plug-in returns,
// its thread waits at the gate, so nothing of the run changes while the watchdog writes it.
// Without a watchdog (the sweep, Python) the gate is off and costs a flag test a call.
#pragma once

#include <chrono>

namespace robosim::controllers {

class PluginGate {
 public:
  // On for the process (the scenario binary, before its worker thread starts).
  static void enable();
  static bool enabled();
  // Takes the gate within `wait` and keeps it (never given back: the process then ends). False when
  // the gate stayed held that long: the run's thread is not inside a plug-in call (it is finishing).
  static bool freeze(std::chrono::milliseconds wait);
  // Gives a frozen gate back (the run finished as the freeze took it: there is nothing to hold).
  static void thaw();
};

// The simulating thread's hold on the gate, for its whole work (a no-op while the gate is off).
class HeldGate {
 public:
  HeldGate();
  ~HeldGate();
  HeldGate(const HeldGate&) = delete;
  HeldGate& operator=(const HeldGate&) = delete;

 private:
  bool held_ = false;
};

// Around a call into a plug-in: the gate let go for its duration, taken again after (where this
// thread holds it; a no-op otherwise).
class OutsideGate {
 public:
  OutsideGate();
  ~OutsideGate();
  OutsideGate(const OutsideGate&) = delete;
  OutsideGate& operator=(const OutsideGate&) = delete;

 private:
  bool released_ = false;
};

}  // namespace robosim::controllers
