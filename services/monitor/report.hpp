#pragma once
// One monitor report (per report period, and the final one at exit) on plain data: per
// topic rate, deadline, misses, liveliness and losses; per stage latency; every node's
// latest diagnostics. The builder turns running counters into per-period figures; the
// formatters write it as a JSON line or a terminal table.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "services/monitor/config.hpp"
#include "services/monitor/deadline.hpp"
#include "services/monitor/miss_log.hpp"
#include "services/monitor/reader_misses.hpp"
#include "services/monitor/stages.hpp"

namespace tweezers::monitor {

// A reader's health counters as the runtime counts them (running totals).
struct TopicCounters {
  std::uint64_t samples = 0;
  std::uint64_t deadline_missed = 0;  // DDS requested-deadline misses
  std::uint64_t liveliness_lost = 0;
  std::uint64_t liveliness_changes = 0;
  std::uint64_t samples_lost = 0;
  std::uint64_t malformed = 0;
  std::uint64_t incompatible_qos = 0;  // writers refused for their QoS (e.g. a longer deadline)
  std::int32_t alive_writers = 0;
  std::int32_t matched = 0;
};

struct TopicInput {
  std::string topic;
  TopicCounters counters;
  GapTracker gaps;
};

struct TopicReport {
  std::string topic;
  double deadline_ms = 0.0;   // 0: no deadline
  double rate_hz = 0.0;       // over the last period
  double mean_rate_hz = 0.0;  // since the first report period began
  TopicCounters total;
  std::uint64_t samples_period = 0;
  std::uint64_t deadline_missed_period = 0;
  std::uint64_t gap_missed = 0;  // deadline periods without a sample, seen by arrival times
  double max_gap_ms = 0.0;
};

struct LatencySummary {
  std::uint64_t count = 0;
  double mean_us = 0.0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  double sum_s = 0.0;
};
LatencySummary summarize(const LatencyHistogram& h) noexcept;

struct StageReport {
  std::string stage;
  LatencySummary period;
  LatencySummary total;
  std::uint64_t invalid = 0;
  LatencyBucketCounts period_buckets{};  // common::kLatencyBoundsNs, not cumulative
  LatencyBucketCounts total_buckets{};
};

struct NodeTopicHealth {
  std::string topic;  // without the "r:"/"w:" prefix
  bool is_writer = false;
  std::uint64_t samples = 0, deadline_missed = 0, liveliness_lost = 0, liveliness_changes = 0,
                samples_lost = 0, malformed = 0;
};

// The latest system/diagnostics of one node.
struct NodeReport {
  std::string node;
  std::uint64_t stamp_ns = 0;     // the node's stamp
  std::uint64_t received_ns = 0;  // the monitor's clock when it arrived
  double age_s = 0.0;             // filled by the builder
  std::uint64_t loop_iterations = 0;
  std::uint64_t loop_overruns = 0;
  double loop_period_us = 0.0;
  double loop_lateness_p99_us = 0.0;
  double loop_lateness_max_us = 0.0;
  LatencyBucketCounts loop_lateness_buckets{};  // since the node started, not cumulative
  double loop_lateness_sum_s = 0.0;
  std::vector<NodeTopicHealth> topics;
  std::vector<std::pair<std::string, std::uint64_t>> counters;
};

// "r:camera/frame" -> {"camera/frame", reader}; a name without a prefix is kept whole.
NodeTopicHealth split_endpoint(const std::string& name);

struct Report {
  std::uint64_t stamp_ns = 0;
  double uptime_s = 0.0;
  double period_s = 0.0;
  bool final = false;
  // The monitor's $TWEEZERS_CLOCK: cross-host stages are valid only when every host runs
  // tai under PTP.
  std::string time_base = "monotonic";
  // The "provenance" object (common/provenance.hpp) as JSON; "" leaves it out.
  std::string provenance_json;
  std::vector<TopicReport> topics;
  std::vector<StageReport> stages;
  std::vector<NodeReport> nodes;
  // Every deadline miss of the monitor's readers, attributed; and per topic, reader and
  // cause, the nodes' readers too (filled by the report loop).
  MissSummary misses;
  std::vector<ReaderMisses> readers;
};

// Misses late by more than the timer floor, over all topics: the figure of real lateness.
std::uint64_t misses_beyond_timer_floor(const MissSummary& m) noexcept;
// The figure a user watches: miss events beyond the timer floor that no machine stall
// covers, the cell's own lateness.
std::uint64_t cell_misses(const MissSummary& m) noexcept;

class ReportBuilder {
 public:
  ReportBuilder(const MonitorConfig& config, std::uint64_t start_ns);
  Report build(std::uint64_t now_ns, const std::vector<TopicInput>& topics,
               const StageLatencies& stages, std::vector<NodeReport> nodes, bool final);

 private:
  const MonitorConfig& config_;
  std::uint64_t start_ns_;
  std::uint64_t last_ns_;
  std::map<std::string, TopicCounters> last_;
};

// One JSON object on one line.
std::string to_json(const Report& r);
// The live terminal table (no escape codes; the caller clears the screen).
std::string format_table(const Report& r);

}  // namespace tweezers::monitor
