#pragma once
// Composition in a launch file: several of its DDS nodes run in one process, as ROS 2
// component containers do. A group names processes of the file; each keeps its own
// entry (config, args, env, rt_priority and cpus, now of its thread) and `--set` still
// reaches it by name. The group is one process to the launcher: it starts where its
// first node stood, and restarts and stops as a whole (docs/design/composition.md).
//
//   composed:
//     - name: pipeline                 # the process's name in the log
//       nodes: [sim, tracker, servo]   # processes below; started in this order
//       executable: tweezers-container # the default
//       restart: never                 # and max_restarts, restart_backoff_s,
//       required: false                #   start_delay_s, ready_pattern, ready_timeout_s,
//       enabled: true                  #   as a process's; enabled: false runs
//                                      #   its nodes as processes of their own
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/launch_spec.hpp"

namespace tweezers::launch {

// Reads root's `composed` list against the processes already parsed from `entries` (the
// processes list's maps, in order). Throws common::ConfigError at the offending key: an
// unknown or repeated node, a node that is not a DDS node or sets a key only a process
// has (restart, ...), a group named as a process.
std::vector<ComposedSpec> parse_composed(const common::ConfigMap& root,
                                         const std::vector<common::ConfigMap>& entries,
                                         const std::vector<ProcessSpec>& processes);

// The processes the launcher runs: each group's enabled nodes become one process of the
// container (common/component_argv.hpp), at the place of the group's first node; the
// rest stay as they are. Required if the group or any of its nodes is; the nodes' env
// merged (two values for one variable are refused). Applied after --set overrides.
// Throws std::invalid_argument.
LaunchSpec compose(const LaunchSpec& spec);

}  // namespace tweezers::launch
