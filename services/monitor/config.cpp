#include "services/monitor/config.hpp"

#include <stdexcept>

namespace tweezers::monitor {

const std::vector<std::string>& monitored_topics() {
  static const std::vector<std::string> kTopics = {
      "camera/frame", "vision/features",  "hand/joint_command", "hand/joint_state",
      "servo/status", "sim/ground_truth", "system/diagnostics"};
  return kTopics;
}

MonitorConfig MonitorConfig::load(const std::string& path) {
  return parse(common::ConfigMap::load_file(path));
}

MonitorConfig MonitorConfig::parse(const common::ConfigMap& root) {
  MonitorConfig c;
  c.camera_rate_hz = root.number("camera_rate_hz", {.min = 0.0, .max = 100000.0});
  c.state_rate_hz =
      root.number_or("state_rate_hz", 1000.0, {.min = 0.0, .max = 100000.0, .min_exclusive = true});
  c.deadline_factor = root.number_or("deadline_factor", 3.0, {.min = 1.0, .max = 1000.0});
  c.report_period_s = root.number_or("report_period_s", 1.0, {.min = 0.05, .max = 3600.0});
  c.reader_depth = static_cast<int>(root.integer_or("reader_depth", 32, {.min = 1, .max = 1000}));
  if (auto w = root.map_if("stall_witness")) {
    c.stall_witness_priority =
        static_cast<int>(w->integer_or("priority", 99, {.min = 0, .max = 99}));
    c.stall_period_ms = w->number_or("period_ms", 2.0, {.min = 0.1, .max = 1000.0});
    c.stall_threshold_us = w->number_or("threshold_us", 500.0, {.min = 50.0, .max = 1e6});
  }
  for (const auto& topic : monitored_topics()) c.topics.push_back({topic, 0});
  if (auto out = root.map_if("outputs")) {
    c.json_out = out->string_or("json_out", "");
    c.metrics_port = static_cast<int>(out->integer_or("metrics_port", 0, {.min = 0, .max = 65535}));
    c.metrics_bind = out->string_or("metrics_bind", "127.0.0.1");
    const std::string live = out->choice_or("live", "auto", {"auto", "on", "off"});
    c.live = live == "on" ? LiveMode::kOn : live == "off" ? LiveMode::kOff : LiveMode::kAuto;
  }
  root.finish();
  return c;
}

void MonitorConfig::set_deadline(const std::string& topic, std::uint64_t deadline_ns) {
  for (auto& t : topics) {
    if (t.topic == topic) {
      t.deadline_ns = deadline_ns;
      return;
    }
  }
  throw std::invalid_argument("'" + topic + "' is not a monitored topic");
}

const TopicDeadline* MonitorConfig::find(const std::string& topic) const {
  for (const auto& t : topics) {
    if (t.topic == topic) return &t;
  }
  return nullptr;
}

}  // namespace tweezers::monitor
