#pragma once
// The deadline of each periodic topic, derived from one camera rate. DDS matches a
// writer and a reader only when the writer's offered deadline is no longer than the
// reader's requested one, so every node must derive the same value from the same rate:
// the Node applies these to every writer and reader it makes (unless an entity
// overrides it), from NodeOptions::camera_rate_hz (--camera-rate, $TWEEZERS_CAMERA_RATE_HZ).
#include <chrono>
#include <optional>
#include <string>

namespace tweezers::runtime {

struct DeadlinePolicy {
  double camera_rate_hz = 0.0;  // 0: no automatic deadlines (lockstep simulation)
  double state_rate_hz = 1000.0;
  double periods = 3.0;  // a miss is this many periods without a sample
};

// nullopt for topics without a deadline (events, status, diagnostics).
std::optional<std::chrono::nanoseconds> deadline_for(const std::string& topic,
                                                     const DeadlinePolicy& policy);

}  // namespace tweezers::runtime
