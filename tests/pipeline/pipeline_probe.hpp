#pragma once
// What a pipeline test drives and watches from outside the pipeline: its own node writing
// system/trial and reading every hand/joint_command, the latest system/diagnostics of each
// node (named counters), and the monitor's JSON-lines reports.
#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/support/test_env.hpp"

// The test's node on the pipeline's domain, with the project's QoS: it starts trials and
// sees every command the servo sends.
struct PipelineDriver {
  PipelineDriver(const std::string& name, int domain)
      : log("test"),
        node({.name = name,
              .domain_id = domain,
              .qos_file = tweezers::test::source_path("config/qos/tweezers.xml")},
             log),
        trial(node.make_writer<tweezers::msgs::TrialControlPubSubType>(
            tweezers::runtime::topics::kTrial, tweezers::runtime::Role::kEvents)),
        commands(node.make_reader<tweezers::msgs::JointCommandPubSubType>(
            tweezers::runtime::topics::kJointCommand, tweezers::runtime::Role::kCommand,
            {.depth = 4096})) {}
  tweezers::common::Logger log;
  tweezers::runtime::Node node;
  tweezers::runtime::Writer<tweezers::msgs::TrialControlPubSubType> trial;
  tweezers::runtime::Reader<tweezers::msgs::JointCommandPubSubType> commands;
};

class DiagnosticsProbe {
 public:
  explicit DiagnosticsProbe(tweezers::runtime::Node& node)
      : reader_(node.make_reader<tweezers::msgs::DiagnosticsPubSubType>(
            tweezers::runtime::topics::kDiagnostics, tweezers::runtime::Role::kDiagnostics,
            {.depth = 64})) {}

  void pump() {
    tweezers::msgs::Diagnostics d;
    while (reader_.take(d)) {
      auto& counters = latest_[d.node().c_str()];
      for (const auto& c : d.counters()) counters[c.name().c_str()] = c.value();
    }
  }
  // The node's latest value of a named counter; nullopt if it never reported it.
  std::optional<std::uint64_t> counter(const std::string& node, const std::string& name) {
    pump();
    const auto n = latest_.find(node);
    if (n == latest_.end()) return std::nullopt;
    const auto c = n->second.find(name);
    if (c == n->second.end()) return std::nullopt;
    return c->second;
  }
  std::uint64_t counter_or_zero(const std::string& node, const std::string& name) {
    return counter(node, name).value_or(0);
  }

 private:
  tweezers::runtime::Reader<tweezers::msgs::DiagnosticsPubSubType> reader_;
  std::map<std::string, std::map<std::string, std::uint64_t>> latest_;
};

// The largest value of a per-topic field over every report in a monitor --json-out file.
inline std::uint64_t monitor_topic_max(const std::string& file, const std::string& topic,
                                       const std::string& field) {
  std::ifstream in(file);
  std::string line;
  std::uint64_t best = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("topics")) continue;
    for (const auto& t : j["topics"]) {
      if (t.value("topic", "") != topic || !t.contains(field)) continue;
      best = std::max<std::uint64_t>(best, t[field].get<std::uint64_t>());
    }
  }
  return best;
}

// The stamp (CLOCK_MONOTONIC ns) of the first monitor report in which a per-topic field
// reached at least min; 0 if none did yet.
inline std::uint64_t monitor_first_stamp(const std::string& file, const std::string& topic,
                                         const std::string& field, std::uint64_t min) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("topics") || !j.contains("stamp_ns")) continue;
    for (const auto& t : j["topics"]) {
      if (t.value("topic", "") != topic || !t.contains(field)) continue;
      if (t[field].get<std::uint64_t>() >= min) return j["stamp_ns"].get<std::uint64_t>();
    }
  }
  return 0;
}
