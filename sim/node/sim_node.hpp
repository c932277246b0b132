#pragma once
// The sim node: the World behind the real cell's topics (DESIGN.md sections 2, 4, 5).
// Publishes camera/frame (by loan), hand/joint_state and sim/ground_truth; takes
// hand/joint_command, system/trial and servo/status. Lockstep (frame k+1 waits for the
// command derived from frame k, or a timeout that counts a miss) or real time.
#include "common/log.hpp"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"
#include "sim/node/sim_config.hpp"

namespace tweezers::sim {

// Runs until shutdown. Throws on configuration or model errors at start-up.
int run_sim_node(const SimConfig& config, const runtime::NodeOptions& options, common::Logger& log,
                 runtime::ShutdownSignal& shutdown);

}  // namespace tweezers::sim
