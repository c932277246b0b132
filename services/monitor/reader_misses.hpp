#pragma once
// Deadline misses per topic, reader and cause: the monitor's own readers (reader
// "monitor"), attributed miss by miss (miss_log.hpp), then every node's readers from
// their system/diagnostics. A node sends counts, not stamps, so its misses are matched
// against what the monitor saw of the same topic's writer: as many as the monitor counted
// writer-late periods on that topic (over this report period and the one before, since a
// node's diagnostics come up to a second late) are writer_late, since every reader sees a
// writer's silence; the rest were written in time, and are delivery_or_reader (the
// delivery to that node, or that node busy). Misses a node counted before the monitor's
// first look at it are unexplained. The machine's stalls are matched the same way: as
// many of a node's misses as the monitor's stall-covered periods on that topic (this
// period and the one before) are counted as during a machine stall, every reader on the
// machine having been stopped with it. One entry per (topic, reader): the
// monitor's own diagnostics repeat its readers' counts, and a series must not appear twice.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "services/monitor/miss_cause.hpp"
#include "services/monitor/miss_log.hpp"

namespace tweezers::monitor {

struct NodeReport;

struct ReaderMisses {
  std::string topic;
  std::string reader;
  // The monitor's reader: deadline periods in its arrival gaps; a node's: DDS's count.
  std::uint64_t missed = 0;
  std::array<std::uint64_t, kMissCauseCount> by_cause{};  // sums to missed
  std::uint64_t machine_stall = 0;  // of missed, during a machine stall (stall_witness.hpp)
};

class ReaderMissTable {
 public:
  // Once per report, with the monitor's misses and every node's latest diagnostics.
  std::vector<ReaderMisses> update(const MissSummary& monitor,
                                   const std::vector<NodeReport>& nodes);

 private:
  struct NodeReader {
    bool known = false;
    std::uint64_t last_count = 0;
    std::uint64_t credit = 0;        // writer-late periods the monitor saw, not yet matched
    std::uint64_t stall_credit = 0;  // machine-stall periods, the same way
    std::uint64_t machine_stall = 0;
    std::array<std::uint64_t, kMissCauseCount> by_cause{};
  };
  // This period's growth of a per-topic running total; seen holds the last total.
  static std::uint64_t growth(std::map<std::string, std::uint64_t>& seen, const std::string& topic,
                              std::uint64_t total);
  std::map<std::string, std::uint64_t> writer_late_seen_;    // per topic, at the last update
  std::map<std::string, std::uint64_t> writer_late_before_;  // per topic, the period before
  std::map<std::string, std::uint64_t> stall_seen_;
  std::map<std::string, std::uint64_t> stall_before_;
  std::map<std::pair<std::string, std::string>, NodeReader> nodes_;
};

}  // namespace tweezers::monitor
