#pragma once
// tweezers-monitor's configuration (config/services/monitor.yaml), validated once.
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace tweezers::monitor {

struct TopicDeadline {
  std::string topic;
  std::uint64_t deadline_ns = 0;  // 0: no deadline
};

enum class LiveMode { kAuto, kOn, kOff };

// The rates and factor are those every node derives its deadlines from (runtime
// deadlines.hpp): DDS matches a writer and a reader only when the writer offers a
// deadline no longer than the reader requests, so the monitor must derive the same.
struct MonitorConfig {
  double camera_rate_hz = 1000.0;  // 0: no deadlines (lockstep simulation)
  double state_rate_hz = 1000.0;
  double deadline_factor = 3.0;  // a miss is this many nominal periods without a sample
  double report_period_s = 1.0;
  int reader_depth = 32;  // the monitor's history per topic, so bursts are not lost to it
  // The per-CPU stall witness (stall_witness.hpp): its SCHED_FIFO priority (0: none) and
  // the lateness of its 1 ms wake-ups taken for the machine stopped.
  int stall_witness_priority = 99;
  double stall_period_ms = 2.0;
  double stall_threshold_us = 500.0;
  std::vector<TopicDeadline> topics;  // every topic the monitor reads, in report order
  std::string json_out;               // JSON lines file; "" = none
  int metrics_port = 0;               // 0 = no HTTP endpoint
  std::string metrics_bind = "127.0.0.1";
  LiveMode live = LiveMode::kAuto;

  // Throws common::ConfigError ("FILE:LINE: key 'x': ...").
  static MonitorConfig load(const std::string& path);
  static MonitorConfig parse(const common::ConfigMap& root);

  // The node fills the deadlines from the runtime's policy, so they match the writers'.
  void set_deadline(const std::string& topic, std::uint64_t deadline_ns);
  const TopicDeadline* find(const std::string& topic) const;
};

// The topics the monitor subscribes to (runtime/role.hpp names), in report order.
const std::vector<std::string>& monitored_topics();

}  // namespace tweezers::monitor
