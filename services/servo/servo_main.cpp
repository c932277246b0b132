// tweezers-servo: resolved-rate visual servoing (services/servo/component.hpp).
#include "runtime/shutdown.hpp"
#include "services/servo/component.hpp"

int main(int argc, char** argv) {
  tweezers::runtime::ShutdownSignal shutdown;  // first, before any thread starts
  return tweezers::servo::servo_component(argc, argv, shutdown);
}
