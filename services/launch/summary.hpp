#pragma once
// What tweezers-launch prints besides its children's lines: the command lines --check
// shows, and the summary of a run (log lines, and JSON with --json).
#include <string>
#include <vector>

#include "common/launch_spec.hpp"
#include "common/log.hpp"
#include "services/launch/supervisor.hpp"

namespace tweezers::launch {

// executables[i] is the resolved path of spec.processes[i] ("" for disabled ones).
void print_commands(const LaunchSpec& spec, const std::vector<std::string>& executables, bool json);

// Each process's last status, and why everything stopped when it was a failure.
void log_result(const LaunchResult& result, const common::Logger& log);
void print_result_json(const LaunchResult& result);

}  // namespace tweezers::launch
