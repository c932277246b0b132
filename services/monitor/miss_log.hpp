#pragma once
// Every deadline miss of the monitor's readers, attributed (miss_cause.hpp) and put in
// its trial's time: counts per topic and cause since start, and the latest misses one by
// one (when, relative to the trial's start and the last trial's stop; how long the gap;
// which stage was late). No miss is left out: those at trial boundaries and those within
// the timer floor are counted like the others, and the latter are also counted apart, so
// the figure of real lateness can leave them out. Plain data: the delivery threads record,
// the report loop reads.
#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "services/monitor/miss_cause.hpp"
#include "services/monitor/stall_log.hpp"

namespace tweezers::monitor {

struct MissEvent {
  std::size_t topic = 0;  // index into MissLog's topics
  MissCause cause = MissCause::kUnexplained;
  std::uint64_t expired_ns = 0;
  double gap_ms = 0.0;
  std::uint64_t periods = 0;
  double excess_us = 0.0;
  bool within_timer_floor = false;
  // The stall witness saw a CPU stopped for at least the lateness within the gap: the
  // machine, not the pipeline (stall_witness.hpp). stalled_us: the longest one CPU was.
  bool machine_stall = false;
  double stalled_us = 0.0;
  std::uint64_t trial_id = 0;    // the trial running or last started (0: none yet)
  bool in_trial = false;         // between that trial's start and its stop
  double since_start_ms = -1.0;  // since that trial's start (-1: no trial yet)
  double since_stop_ms = -1.0;   // since the last trial's stop (-1: none stopped yet)
};

struct TopicMisses {
  std::string topic;
  std::array<std::uint64_t, kMissCauseCount> events{};   // gaps longer than the deadline
  std::array<std::uint64_t, kMissCauseCount> periods{};  // deadline periods in them
  std::uint64_t within_timer_floor = 0;                  // events late by no more than it
  std::uint64_t machine_stall = 0;                       // events the machine's stalls cover
  std::uint64_t machine_stall_periods = 0;               // deadline periods in them
  std::uint64_t cell = 0;      // events beyond the timer floor and not a machine stall
  std::uint64_t in_trial = 0;  // events while a trial ran
  MissEvent longest;  // the longest gap so far (periods 0: none), kept past the recent ones
};

struct MissSummary {
  std::string reader = "monitor";
  double timer_floor_us = 0.0;  // what the monitor's own timers resolve (p99 lateness)
  bool stalls_watched = false;  // the stall witness ran
  std::string stall_witness;    // why not, when it did not
  std::uint64_t stalls = 0;     // stalls it saw (all CPUs)
  double longest_stall_ms = 0.0;
  std::vector<TopicMisses> topics;
  std::vector<MissEvent> recent;  // oldest first
  std::uint64_t events_total = 0;
};

class MissLog {
 public:
  // stalls: the stall witness's (may be null or not running: no miss is then taken for
  // the machine's); must outlive the log.
  MissLog(std::vector<std::string> topics, std::uint64_t timer_floor_ns,
          std::size_t recent_capacity = 64, const StallLogs* stalls = nullptr);

  // sim/ground_truth's delivery thread: a trial is running (outcome still open) or has
  // its outcome. No allocation.
  void on_trial(std::uint64_t trial_id, bool running, std::uint64_t now_ns) noexcept;
  // A reader's delivery thread. No allocation.
  void record(std::size_t topic, const GapMiss& miss) noexcept;
  // The topic's index, or topics().size() when it is not logged.
  std::size_t index_of(const std::string& topic) const noexcept;

  MissSummary summary() const;

 private:
  const std::uint64_t timer_floor_ns_;
  const StallLogs* stalls_;
  mutable std::mutex mutex_;
  std::vector<TopicMisses> topics_;
  std::vector<MissEvent> ring_;  // allocated once
  std::size_t next_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t trial_id_ = 0;
  bool trial_running_ = false;
  std::uint64_t trial_start_ns_ = 0;
  std::uint64_t trial_stop_ns_ = 0;
};

}  // namespace tweezers::monitor
