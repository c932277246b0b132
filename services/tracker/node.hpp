#pragma once
// The tracker's DDS shell: camera/frame in (loaned, zero copy), Tracker::step, and
// vision/features out with the frame's trace and features_pub_ns.
#include "common/cli.hpp"
#include "common/log.hpp"
#include "runtime/shutdown.hpp"
#include "services/tracker/config.hpp"

namespace tweezers::tracker {

int run_node(const common::Cli& cli, const TrackerConfig& config, common::Logger& log,
             runtime::ShutdownSignal& shutdown);

}  // namespace tweezers::tracker
