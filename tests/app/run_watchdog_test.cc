// The watchdog (app/run_watchdog.h) as the scenario binary uses it: work that finishes returns (its
// exception passed on), and work stuck inside a plug-in call after a stop request is handed to
// take_over, whose code the process ends with. The binary's own cases (a real plug-in that never
// returns, SIGINT, SIGTERM, --timeout, the sweep) are tests/outside/bad_plugins_test.cc's.
#include "app/run_watchdog.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "controllers/plugin_gate.h"

namespace robosim::app {
namespace {

using namespace std::chrono_literals;

TEST(RunWatchdog, WorkThatFinishesReturnsAndItsExceptionIsPassedOn) {
  Watch watch;
  watch.stop_requested = [] { return false; };
  watch.take_over = [] { return 9; };
  watch.abandon = [] { return 9; };
  bool ran = false;
  runWatched([&] { ran = true; }, watch);
  EXPECT_TRUE(ran);
  EXPECT_THROW(runWatched([] { throw std::runtime_error("the work's own error"); }, watch), std::runtime_error);
}

TEST(RunWatchdog, AStopThatAPluginCallDoesNotHeedIsTakenOverWithinTheGrace) {
  // In a child process: the take-over ends it.
  EXPECT_EXIT(
      {
        Watch watch;
        watch.stop_requested = [] { return true; };  // asked at once
        watch.take_over = [] { return 7; };
        watch.abandon = [] { return 8; };
        watch.grace = 100ms;
        runWatched([] {
          const controllers::OutsideGate plugin_call;  // a plug-in's call that never returns
          for (;;) std::this_thread::sleep_for(10ms);
        }, watch);
      },
      ::testing::ExitedWithCode(7), "");
}

TEST(RunWatchdog, WorkStuckOutsideAPluginCallIsAbandoned) {
  EXPECT_EXIT(
      {
        Watch watch;
        watch.stop_requested = [] { return true; };
        watch.take_over = [] { return 7; };
        watch.abandon = [] { return 8; };
        watch.grace = 100ms;
        runWatched([] {
          for (;;) std::this_thread::sleep_for(10ms);  // robosim's own code (a plug-in's loader): the gate held
        }, watch);
      },
      ::testing::ExitedWithCode(8), "");
}

}  // namespace
}  // namespace robosim::app
