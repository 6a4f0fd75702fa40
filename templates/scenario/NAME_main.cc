// build/@NAME@: the exercise of @NAME@.cc as a program of its own, the same compiled object as the
// plug-in build/lib@NAME@.so (CMakeLists.txt): robosim's standard command line, its relative model
// files found beside the program.
#include "app/exercise_program.h"

ROBOSIM_EXERCISE_PROGRAM_MAIN()
