#pragma once
// tweezers-monitor's configuration (config/services/monitor.yaml), validated once.
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace tweezers::monitor {

// Which nominal rate a topic's deadline derives from.
enum class RateSource { kCamera, kState, kNone };

struct TopicDeadline {
  std::string topic;
  RateSource source = RateSource::kNone;
  std::uint64_t deadline_ns = 0;  // 0: no deadline
};

enum class LiveMode { kAuto, kOn, kOff };

struct MonitorConfig {
  double camera_rate_hz = 500.0;
  double state_rate_hz = 1000.0;
  double deadline_factor = 2.0;
  double report_period_s = 1.0;
  int reader_depth = 32;  // the monitor's history per topic, so bursts are not lost to it
  std::vector<TopicDeadline> topics;  // every topic the monitor reads, in a fixed order
  std::string json_out;               // JSON lines file; "" = none
  int metrics_port = 0;               // 0 = no HTTP endpoint
  std::string metrics_bind = "127.0.0.1";
  LiveMode live = LiveMode::kAuto;

  // Throws common::ConfigError ("FILE:LINE: key 'x': ...").
  static MonitorConfig load(const std::string& path);
  static MonitorConfig parse(const common::ConfigMap& root);

  // Recomputes every deadline from the rates (after a command-line rate override).
  void derive_deadlines();
  const TopicDeadline* find(const std::string& topic) const;
};

// The topics the monitor subscribes to (runtime/role.hpp names), in report order.
const std::vector<std::string>& monitored_topics();

}  // namespace tweezers::monitor
