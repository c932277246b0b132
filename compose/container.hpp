#pragma once
// Runs components in one process: each in a thread of its own, with its own argv (and
// so its own participant, configuration and logger), its thread's SCHED_FIFO priority
// and CPU affinity, and one ShutdownSignal for all. When any component returns, the
// others are asked to stop: the process is one unit to its supervisor.
#include <vector>

#include "common/component_argv.hpp"
#include "common/log.hpp"
#include "runtime/shutdown.hpp"

namespace tweezers::compose {

// Loads the QoS profiles files the components name (--qos, else
// $FASTRTPS_DEFAULT_PROFILES_FILE) once, before any component's thread starts: Fast DDS's
// profile manager is process-wide and not safe to fill from several threads at once; a
// Node's later load of the same file is then a look-up. Throws runtime::RuntimeError.
void preload_profiles(const std::vector<common::ComponentRun>& runs, const common::Logger& log);

// Every run's component must exist (compose/registry.hpp). Returns the first non-zero
// exit code among them in the order they ended, else 0.
int run_components(const std::vector<common::ComponentRun>& runs, runtime::ShutdownSignal& shutdown,
                   const common::Logger& log);

}  // namespace tweezers::compose
