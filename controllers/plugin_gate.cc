#include "controllers/plugin_gate.h"

#include <atomic>
#include <mutex>

namespace robosim::controllers {
namespace {

std::atomic<bool> g_enabled{false};
std::timed_mutex g_gate;
thread_local bool t_holding = false;  // this thread holds the gate now

}  // namespace

void PluginGate::enable() { g_enabled = true; }
bool PluginGate::enabled() { return g_enabled.load(std::memory_order_relaxed); }

bool PluginGate::freeze(std::chrono::milliseconds wait) { return g_gate.try_lock_for(wait); }
void PluginGate::thaw() { g_gate.unlock(); }

HeldGate::HeldGate() {
  if (!PluginGate::enabled() || t_holding) return;
  g_gate.lock();
  held_ = t_holding = true;
}

HeldGate::~HeldGate() {
  if (!held_) return;
  t_holding = false;
  g_gate.unlock();
}

OutsideGate::OutsideGate() {
  if (!t_holding) return;
  t_holding = false;
  g_gate.unlock();
  released_ = true;
}

OutsideGate::~OutsideGate() {
  if (!released_) return;
  g_gate.lock();  // after a freeze: waits here for good
  t_holding = true;
}

}  // namespace robosim::controllers
