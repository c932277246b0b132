// The servo node (services/servo/node.hpp) behind its command line, as a component:
// tweezers-servo (servo_main.cpp) runs it alone, tweezers-container beside others.
#include "services/servo/component.hpp"

#include "common/cli.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "runtime/options.hpp"
#include "services/servo/node.hpp"

namespace rt = tweezers::runtime;

int tweezers::servo::servo_component(int argc, char** argv, rt::ShutdownSignal& shutdown) {
  common::Cli cli("tweezers-servo",
                  "Resolved-rate visual servoing of the tweezers tip onto the grain "
                  "(vision/features + hand/joint_state -> hand/joint_command, servo/status).");
  // No shared memory by default: the launch files restart the servo on failure, and a
  // servo SIGKILLed inside one of Fast DDS's shared-memory locks would otherwise stall or
  // abort its peers, the bridge included (runtime/shared_memory.hpp).
  rt::add_node_options(cli, "servo", "config/services/servo.yaml", /*shared_memory=*/false);
  cli.flag("check",
           "load the configuration and the model, print the derived grip forces "
           "and task joints, and exit");
  cli.flag("json", "with --check: print as JSON");
  cli.epilog("exit codes: 0 ok, 1 bad configuration or model, 2 usage error");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("servo");
  // An option value refused after parsing (--domain, --log-level) exits 1 here, not 2.
  return common::run_main(log, {.usage = 1}, [&]() -> int {
    rt::configure_logger(cli, log);
    return run_node(cli, log, shutdown);
  });
}
