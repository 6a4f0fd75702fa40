#include "app/run_watchdog.h"

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "controllers/plugin_gate.h"

namespace robosim::app {

namespace {

[[noreturn]] void endProcess(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);  // the frozen worker cannot be joined; nothing of it runs again
}

}  // namespace

void runWatched(const std::function<void()>& work, const Watch& watch) {
  using Clock = std::chrono::steady_clock;
  if (watch.freeze) controllers::PluginGate::enable();
  std::mutex m;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    {
      const controllers::HeldGate hold;
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
    }  // the gate let go before `done`: a freeze that then succeeds finds the work over
    std::lock_guard<std::mutex> lock(m);
    done = true;
    finished.notify_all();
  });
  std::optional<Clock::time_point> asked;
  std::unique_lock<std::mutex> lock(m);
  while (!finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
    if (!asked && watch.stop_requested()) asked = Clock::now();
    if (!asked || Clock::now() - *asked < watch.grace) continue;
    lock.unlock();
    if (!watch.freeze) endProcess(watch.take_over());
    const bool frozen = controllers::PluginGate::freeze(std::chrono::milliseconds(200));
    lock.lock();
    if (done) {  // it finished meanwhile: nothing to take over
      if (frozen) controllers::PluginGate::thaw();
      break;
    }
    if (frozen) {
      lock.unlock();
      endProcess(watch.take_over());
    }
    if (Clock::now() - *asked > 2 * watch.grace) {
      lock.unlock();
      endProcess(watch.abandon());
    }
  }
  lock.unlock();
  worker.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace robosim::app
