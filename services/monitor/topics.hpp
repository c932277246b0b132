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

#include "runtime/node.hpp"
#include "services/monitor/config.hpp"
#include "services/monitor/miss_log.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stages.hpp"
#include "services/monitor/taps.hpp"

namespace tweezers::monitor {

class TopicWatchers {
 public:
  // Every gap longer than a topic's deadline goes to misses, attributed; sim/ground_truth
  // gives it the trials' times. taps (may be empty) also receive the samples. Both must
  // outlive this object.
  TopicWatchers(runtime::Node& node, const MonitorConfig& config, MissLog& misses,
                const Taps& taps = {});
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
    std::size_t miss_index = 0;      // in MissLog
    SampleStamps last;               // the previous sample's, for the next gap's cause
    runtime::DataCallback callback;  // declared last in Watch: stopped first
  };
  template <class PST, class OnSample>
  void watch(runtime::Node& node, const std::string& topic, runtime::Role role,
             std::optional<int> depth, OnSample on_sample);
  // on_sample returns the writer's stamp of the sample (0: none).
  void arrived(Watch& w, SampleStamps stamps);

  const MonitorConfig& config_;
  MissLog& misses_;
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
