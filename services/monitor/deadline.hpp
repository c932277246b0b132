#pragma once
// Deadline bookkeeping on arrival times, beside the DDS requested-deadline counter: the
// monitor's own view of each topic's silences (how many deadline periods passed without a
// sample, the longest gap), and the rate over a report period. Before a topic's first
// sample nothing is missed: a topic nobody publishes yet is not late.
#include <cstdint>

namespace tweezers::monitor {

// The deadline of a topic whose nominal rate is rate_hz: factor nominal periods, in ns.
// 0 when rate_hz is 0 (no deadline). Throws std::invalid_argument for negative or
// non-finite inputs or a factor below 1.
std::uint64_t deadline_period_ns(double rate_hz, double factor);

// Samples per second between two readings of a counter; 0 when no time passed.
double rate_hz(std::uint64_t count_before, std::uint64_t count_now, std::uint64_t before_ns,
               std::uint64_t now_ns) noexcept;

class GapTracker {
 public:
  explicit GapTracker(std::uint64_t deadline_ns = 0) : deadline_ns_(deadline_ns) {}

  void on_sample(std::uint64_t arrival_ns) noexcept;

  // Deadline periods missed so far, counting a silence still going on at now_ns.
  std::uint64_t missed(std::uint64_t now_ns) const noexcept;
  // Silences longer than the deadline that have ended.
  std::uint64_t gaps() const noexcept { return gaps_; }
  // Longest time between two samples (or since the last one, at now_ns).
  std::uint64_t max_gap_ns(std::uint64_t now_ns) const noexcept;
  std::uint64_t deadline_ns() const noexcept { return deadline_ns_; }
  std::uint64_t samples() const noexcept { return samples_; }

 private:
  std::uint64_t deadline_ns_;
  std::uint64_t last_ns_ = 0;
  std::uint64_t samples_ = 0;
  std::uint64_t missed_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t max_gap_ns_ = 0;
};

}  // namespace tweezers::monitor
