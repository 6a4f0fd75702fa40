// An exercise plug-in: an exercise of one's own (scenarios/scenario.h) in a shared library, built
// against an installed robosim (find_package(robosim), linking robosim::scenarios), that every door
// runs by its path exactly as it runs a scenario of the catalog:
//
//   robosim ./libpendulum.so [--set ... --controller ... --render all --check]
//   robosim-sweep ./libpendulum.so --grid KP=10:40:4
//   robosim.run("./libpendulum.so", set={"KP": 20})
//
// The library exports two C symbols, which ROBOSIM_EXERCISE_PLUGIN below writes:
//   robosim_exercise_plugin_abi  an int, kExercisePluginAbi of the headers it was built with; robosim
//                                refuses a library of another version (exit 2)
//   robosim_exercise_plugin      fills an ExercisePlugin: the exercise's name, version and factory
//
// A relative model file of the exercise (ScenarioInfo::model, ::controller_model, defaultModel()) is
// found beside the library (or in ExercisePlugin::model_dir, relative to the library's folder), never
// in the working directory: the same run gives the same outputs wherever it is started. A model the
// user names (--set model=FILE) is the user's path, relative to the working directory.
//
//   std::unique_ptr<robosim::scenarios::Scenario> makePendulum();
//   ROBOSIM_EXERCISE_PLUGIN(pendulum_setpoint, makePendulum)
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "scenarios/scenario.h"

namespace robosim::scenarios {

// Raised whenever a type that crosses the boundary changes (Scenario, Plan, Assessment, Run, Report,
// ExercisePlugin, or the controller plug-in interface beneath them).
constexpr int kExercisePluginAbi = 1;

struct ExercisePlugin {
  std::string name;       // the exercise's name: summary.json "scenario", out/NAME, messages
  std::string version;    // the plug-in's own version string, recorded in summary.json
  std::function<std::unique_ptr<Scenario>()> make;
  std::string model_dir;  // where its relative model files are, relative to the library's folder ("": there)
};

}  // namespace robosim::scenarios

// The two symbols of an exercise plug-in: `name` a bare word, `factory` a function returning a
// std::unique_ptr<Scenario>.
#define ROBOSIM_EXERCISE_PLUGIN(name, factory)                                                          \
  extern "C" __attribute__((visibility("default"))) const int robosim_exercise_plugin_abi =            \
      ::robosim::scenarios::kExercisePluginAbi;                                                        \
  extern "C" __attribute__((visibility("default"))) void robosim_exercise_plugin(                      \
      ::robosim::scenarios::ExercisePlugin* out) {                                                     \
    *out = ::robosim::scenarios::ExercisePlugin{ROBOSIM_EXERCISE_TEXT(name), ROBOSIM_EXERCISE_VERSION_STRING, \
                                                &factory, ""};                                         \
  }
// The name as a string, macros in it expanded first.
#define ROBOSIM_EXERCISE_TEXT(x) ROBOSIM_EXERCISE_TEXT_(x)
#define ROBOSIM_EXERCISE_TEXT_(x) #x

#ifndef ROBOSIM_EXERCISE_VERSION_STRING
#define ROBOSIM_EXERCISE_VERSION_STRING ""
#endif
