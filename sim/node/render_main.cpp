// tweezers-sim: the simulator's command-line entry (sim/node/component.hpp). `render`
// draws one frame of a scenario offline and prints where the target centre and
// tweezers_tip truly are.
#include "runtime/shutdown.hpp"
#include "sim/node/component.hpp"

int main(int argc, char** argv) {
  tweezers::runtime::ShutdownSignal shutdown;  // first, before any thread starts
  return tweezers::sim::sim_component(argc, argv, shutdown);
}
