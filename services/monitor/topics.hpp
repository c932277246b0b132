#pragma once
// The monitor's DDS shell: one reader per topic, drained in Fast DDS's delivery thread as
// samples arrive (Reader::on_data: arrival times feed the gap tracker; stamps feed the
// stage latencies; diagnostics are kept per node). Everything it records is plain data for
// the DDS-free statistics in this folder.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "services/monitor/config.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stages.hpp"
#include "services/monitor/taps.hpp"
#include "services/runtime/node.hpp"

namespace tweezers::monitor {

class TopicWatchers {
 public:
  // taps (may be empty) also receive the samples; they must outlive this object.
  TopicWatchers(runtime::Node& node, const MonitorConfig& config, const Taps& taps = {});
  ~TopicWatchers();
  TopicWatchers(const TopicWatchers&) = delete;
  TopicWatchers& operator=(const TopicWatchers&) = delete;

  // Health counters and gap trackers of every topic, now.
  std::vector<TopicInput> topics();
  // Calls fn(StageLatencies&) under the stages' lock (build a report, clear the period).
  void with_stages(const std::function<void(StageLatencies&)>& fn);
  std::vector<NodeReport> nodes();

 private:
  struct Watch {
    std::string topic;
    const runtime::TopicHealth* health = nullptr;
    std::mutex mutex;
    GapTracker gaps;
    runtime::DataCallback callback;  // declared last in Watch: stopped first
  };
  template <class PST, class OnSample>
  void watch(runtime::Node& node, const std::string& topic, runtime::Role role,
             std::optional<int> depth, OnSample on_sample);
  void arrived(Watch& w, std::uint64_t now_ns);

  const MonitorConfig& config_;
  const Taps taps_;
  std::vector<std::shared_ptr<void>> readers_;  // type-erased runtime::Reader<...>
  // After readers_, so the watches' callbacks stop before any reader goes.
  std::vector<std::unique_ptr<Watch>> watches_;
  std::mutex stages_mutex_;
  StageLatencies stages_;
  std::mutex nodes_mutex_;
  std::map<std::string, NodeReport> nodes_;
};

}  // namespace tweezers::monitor
