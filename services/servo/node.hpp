#pragma once
// The servo's DDS binding on the lifecycle host (runtime/lifecycle.hpp): per features
// message one hand/joint_command (the features' trace, command_pub_ns filled) and one
// servo/status. No features within the freshness age: a hold command, counted.
#include "common/cli.hpp"
#include "common/log.hpp"
#include "runtime/shutdown.hpp"

namespace tweezers::servo {

// Loads --config and the model, then runs until shutdown (or prints what --check asks).
// Throws on configuration or model errors at start-up.
int run_node(const common::Cli& cli, common::Logger& log, runtime::ShutdownSignal& shutdown);

}  // namespace tweezers::servo
