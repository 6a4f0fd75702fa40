// main() of every scenario binary: ROBOSIM_SCENARIO_NAME is set per executable (CMake).
#include "app/cli.h"

int main(int argc, char** argv) { return robosim::app::runScenarioCli(ROBOSIM_SCENARIO_NAME, argc, argv); }
