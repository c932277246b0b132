#include "services/monitor/config.hpp"

#include <stdexcept>

#include "services/monitor/deadline.hpp"

namespace tweezers::monitor {

const std::vector<std::string>& monitored_topics() {
  static const std::vector<std::string> kTopics = {
      "camera/frame", "vision/features",  "hand/joint_command", "hand/joint_state",
      "servo/status", "sim/ground_truth", "system/diagnostics"};
  return kTopics;
}

namespace {

RateSource default_source(const std::string& topic) {
  if (topic == "hand/joint_state") return RateSource::kState;
  if (topic == "system/diagnostics") return RateSource::kNone;
  return RateSource::kCamera;
}

RateSource parse_source(const std::string& text) {
  if (text == "camera") return RateSource::kCamera;
  if (text == "state") return RateSource::kState;
  return RateSource::kNone;
}

}  // namespace

MonitorConfig MonitorConfig::load(const std::string& path) {
  return parse(common::ConfigMap::load_file(path));
}

MonitorConfig MonitorConfig::parse(const common::ConfigMap& root) {
  MonitorConfig c;
  c.camera_rate_hz =
      root.number("camera_rate_hz", {.min = 0.0, .max = 100000.0, .min_exclusive = true});
  c.state_rate_hz =
      root.number_or("state_rate_hz", 1000.0, {.min = 0.0, .max = 100000.0, .min_exclusive = true});
  c.deadline_factor = root.number_or("deadline_factor", 2.0, {.min = 1.0, .max = 1000.0});
  c.report_period_s = root.number_or("report_period_s", 1.0, {.min = 0.05, .max = 3600.0});
  c.reader_depth = static_cast<int>(root.integer_or("reader_depth", 32, {.min = 1, .max = 1000}));
  for (const auto& topic : monitored_topics()) {
    c.topics.push_back({topic, default_source(topic), 0});
  }
  if (auto topics = root.map_if("deadlines")) {
    for (const auto& key : topics->keys()) {
      TopicDeadline* t = nullptr;
      for (auto& candidate : c.topics) {
        if (candidate.topic == key) t = &candidate;
      }
      if (t == nullptr) {
        std::string known;
        for (const auto& n : monitored_topics()) known += (known.empty() ? "" : ", ") + n;
        topics->fail(key, "not a monitored topic (topics: " + known + ")");
      }
      t->source = parse_source(topics->choice(key, {"camera", "state", "none"}));
    }
  }
  if (auto out = root.map_if("outputs")) {
    c.json_out = out->string_or("json_out", "");
    c.metrics_port = static_cast<int>(out->integer_or("metrics_port", 0, {.min = 0, .max = 65535}));
    c.metrics_bind = out->string_or("metrics_bind", "127.0.0.1");
    const std::string live = out->choice_or("live", "auto", {"auto", "on", "off"});
    c.live = live == "on" ? LiveMode::kOn : live == "off" ? LiveMode::kOff : LiveMode::kAuto;
  }
  root.finish();
  c.derive_deadlines();
  return c;
}

void MonitorConfig::derive_deadlines() {
  for (auto& t : topics) {
    const double rate = t.source == RateSource::kCamera  ? camera_rate_hz
                        : t.source == RateSource::kState ? state_rate_hz
                                                         : 0.0;
    t.deadline_ns = deadline_period_ns(rate, deadline_factor);
  }
}

const TopicDeadline* MonitorConfig::find(const std::string& topic) const {
  for (const auto& t : topics) {
    if (t.topic == topic) return &t;
  }
  return nullptr;
}

}  // namespace tweezers::monitor
