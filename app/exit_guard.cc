#include "app/exit_guard.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>

namespace robosim::app {
namespace {
std::atomic<void (*)()> g_guard{nullptr};
}  // namespace

void setExitGuard(void (*guard)()) { g_guard = guard; }

}  // namespace robosim::app

// The C library's exit(), called through here (see exit_guard.h).
extern "C" void exit(int status) noexcept {
  if (void (*guard)() = robosim::app::g_guard.load()) {
    try {
      guard();  // returns when the call is not one it handles
    } catch (...) {
      std::_Exit(status == 0 ? 1 : status);
    }
  }
  using CExit = void (*)(int);
  static const CExit c_exit = reinterpret_cast<CExit>(dlsym(RTLD_NEXT, "exit"));
  c_exit(status);
  __builtin_unreachable();
}
