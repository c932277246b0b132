#pragma once
// The simulator as a component: its command line and run, given the process's one
// ShutdownSignal. tweezers-sim's main() is this call; tweezers-container runs it in a
// thread beside other components (compose/README.md).
#include "runtime/shutdown.hpp"

namespace tweezers::sim {

// argv as a main() gets it (argv[0] the program name). Returns the exit code.
int sim_component(int argc, char** argv, runtime::ShutdownSignal& shutdown);

}  // namespace tweezers::sim
