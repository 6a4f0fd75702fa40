// The plug-in gate (controllers/plugin_gate.h): a watchdog freezes the run's thread only while it is
// inside a plug-in's call, and then keeps it from going on when the call returns.
#include "controllers/plugin_gate.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace robosim::controllers {
namespace {

using namespace std::chrono_literals;

TEST(PluginGate, AFreezeTakesTheRunInsideAPluginCallAndHoldsItThere) {
  PluginGate::enable();
  std::atomic<bool> inside{false}, returned{false}, release{false};
  std::thread run([&] {
    const HeldGate hold;
    {
      const OutsideGate plugin_call;  // the plug-in's code: "stuck" until told
      inside = true;
      while (!release) std::this_thread::sleep_for(1ms);
    }  // back from the plug-in: waits at the gate while it is frozen
    returned = true;
  });
  while (!inside) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(PluginGate::freeze(1000ms)) << "the run's thread is inside a plug-in call: the gate is free";
  release = true;
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(returned) << "the run went on past a frozen gate";
  PluginGate::thaw();
  run.join();
  EXPECT_TRUE(returned);
}

TEST(PluginGate, ARunOutsideAPluginCallCannotBeFrozen) {
  PluginGate::enable();
  std::atomic<bool> holding{false}, done{false};
  std::thread run([&] {
    const HeldGate hold;  // robosim's own work: the gate stays held
    holding = true;
    while (!done) std::this_thread::sleep_for(1ms);
  });
  while (!holding) std::this_thread::sleep_for(1ms);
  EXPECT_FALSE(PluginGate::freeze(50ms));
  done = true;
  run.join();
  EXPECT_TRUE(PluginGate::freeze(50ms)) << "a finished run leaves the gate free";
  PluginGate::thaw();
}

}  // namespace
}  // namespace robosim::controllers
