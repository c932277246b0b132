// tweezers-container: several nodes in one process (compose/README.md). The launcher
// writes its command line from a launch file's `composed:` group.
#include <cstdio>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/component_argv.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "compose/container.hpp"
#include "compose/registry.hpp"
#include "runtime/shutdown.hpp"

namespace {

using namespace tweezers;

void print_usage() {
  std::printf(
      "usage: tweezers-container --component EXECUTABLE [--rt-priority P] [--cpus A,B] -- "
      "ARGS... [--component ...]\n       tweezers-container --list\n\n"
      "Runs the components named, each in a thread of its own with its own arguments (as "
      "its executable would get them), one participant each, and stops them all on "
      "SIGINT/SIGTERM or when one returns. A launch file's `composed:` group writes this "
      "command line (services/launch/README.md).\n\ncomponents: %s\n"
      "exit status: the first non-zero status a component returned, else 0; 2 on a bad "
      "command line.\n",
      compose::component_names().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ShutdownSignal shutdown;  // first, before any thread starts
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    print_usage();
    return 0;
  }
  if (args.size() == 1 && args[0] == "--list") {
    for (const auto& c : compose::components())
      std::printf("%.*s\n", static_cast<int>(c.executable.size()), c.executable.data());
    return 0;
  }
  common::Logger log("container");
  return common::run_main(log, {.usage = 2}, [&]() -> int {
    std::vector<common::ComponentRun> runs;
    try {
      runs = common::parse_component_argv(args);
    } catch (const std::invalid_argument& e) {
      throw common::CliError(std::string(e.what()) + " (see --help)");
    }
    if (runs.empty()) throw common::CliError("no --component given (see --help)");
    for (const auto& r : runs) {
      if (compose::find_component(r.component) == nullptr) {
        throw common::CliError("no component '" + r.component +
                               "' (components: " + compose::component_names() + ")");
      }
    }
    compose::preload_profiles(runs, log);
    return compose::run_components(runs, shutdown, log);
  });
}
