// main() of an exercise plug-in's program of its own: the same compiled exercise as the plug-in
// (scenarios/exercise_plugin.h, ROBOSIM_EXERCISE_PLUGIN), linked into an executable whose main is
// one line in a file of its own, so that the exercise is compiled once for both:
//
//   // my_exercise_main.cc
//   #include "app/exercise_program.h"
//   ROBOSIM_EXERCISE_PROGRAM_MAIN()
//
// The program has the standard command line of every scenario binary; the exercise's relative model
// files are found beside the executable (or in ExercisePlugin::model_dir relative to it). This header
// declares only what main() needs: the file compiles in a fraction of a second.
#pragma once

namespace robosim::scenarios {
struct ExercisePlugin;
}  // namespace robosim::scenarios

// Defined by ROBOSIM_EXERCISE_PLUGIN in the exercise's own file.
extern "C" void robosim_exercise_plugin(robosim::scenarios::ExercisePlugin* out);

namespace robosim::app {
// Runs the exercise `describe` fills with the process's arguments (app/cli.h, runScenarioCli).
int runExerciseProgram(void (*describe)(scenarios::ExercisePlugin*), int argc, char** argv);
}  // namespace robosim::app

#define ROBOSIM_EXERCISE_PROGRAM_MAIN()                                           \
  int main(int argc, char** argv) {                                              \
    return ::robosim::app::runExerciseProgram(&robosim_exercise_plugin, argc, argv); \
  }
