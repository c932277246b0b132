#pragma once
// The command line of a composed process (tweezers-container): which components it runs
// and, for each, its thread's scheduling and its own argv. The launcher writes it
// (launch_compose.hpp), the container reads it (compose/), so the format lives here once:
//
//   --component tweezers-sim [--rt-priority 90] [--cpus 1,0] -- --config sim.yaml ...
//   --component tweezers-tracker -- ...
//
// A component's arguments run from its "--" to the next "--component" or the end.
#include <string>
#include <vector>

namespace tweezers::common {

struct ComponentRun {
  std::string component;          // the executable it stands for: "tweezers-sim"
  int rt_priority = 0;            // SCHED_FIFO 1..99 of its thread; 0: normal scheduling
  std::vector<int> cpus;          // its thread's CPU affinity; empty: any CPU
  std::vector<std::string> args;  // its argv after the program name
};

// Throws std::invalid_argument when an argument would not read back (an argument that
// is "--component", a component name that is empty or starts with '-').
std::vector<std::string> component_argv(const std::vector<ComponentRun>& runs);

// Throws std::invalid_argument naming the argument and what was expected.
std::vector<ComponentRun> parse_component_argv(const std::vector<std::string>& argv);

}  // namespace tweezers::common
