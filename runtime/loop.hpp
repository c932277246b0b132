#pragma once
// A periodic loop on CLOCK_MONOTONIC with absolute wake-ups (no drift), counting
// overruns and the lateness of each wake-up, with optional real-time scheduling.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>

#include "common/latency_buckets.hpp"
#include "common/log.hpp"

namespace tweezers::runtime {

struct RealtimeOptions {
  int fifo_priority = 0;     // SCHED_FIFO priority 1..99; 0 keeps normal scheduling
  int cpu = -1;              // pin to this CPU; -1 leaves affinity alone
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

// Applies the options to the calling thread (and mlockall to the process). Where the
// process is not permitted it logs a clear warning and carries on; returns whether all
// requested settings took effect.
bool apply_realtime(const RealtimeOptions& options, common::Logger& log);

// Wake-up lateness and overruns; written by the loop thread, read by diagnostics.
class LoopStats {
 public:
  static constexpr std::size_t kBuckets = 2048;  // 1 us buckets; the last is "2 ms or more"

  void record(std::uint64_t lateness_ns, bool overrun) noexcept;
  std::uint64_t iterations() const noexcept { return iterations_.load(); }
  std::uint64_t overruns() const noexcept { return overruns_.load(); }
  double max_lateness_us() const noexcept { return static_cast<double>(max_ns_.load()) / 1e3; }
  double lateness_percentile_us(double q) const noexcept;
  // Wake-ups per common::kLatencyBoundsNs bucket and the sum of lateness, since start
  // (exported as a Prometheus histogram through system/diagnostics).
  std::uint64_t lateness_bucket(std::size_t i) const noexcept {
    return export_buckets_[i].load(std::memory_order_relaxed);
  }
  double lateness_sum_s() const noexcept {
    return static_cast<double>(sum_ns_.load(std::memory_order_relaxed)) / 1e9;
  }
  double period_us() const noexcept { return period_us_.load(); }
  void set_period_us(double p) noexcept { period_us_.store(p); }

 private:
  std::array<std::atomic<std::uint32_t>, kBuckets> buckets_{};
  std::array<std::atomic<std::uint64_t>, common::kLatencyBuckets> export_buckets_{};
  std::atomic<std::uint64_t> sum_ns_{0};
  std::atomic<std::uint64_t> iterations_{0};
  std::atomic<std::uint64_t> overruns_{0};
  std::atomic<std::uint64_t> max_ns_{0};
  std::atomic<double> period_us_{0.0};
};

class PeriodicLoop {
 public:
  explicit PeriodicLoop(std::chrono::nanoseconds period);

  // Calls step(now_ns) once per period until keep_going() returns false. A step that
  // runs past the next wake-up is an overrun: the loop skips the missed ticks rather
  // than bursting to catch up.
  void run(const std::function<bool()>& keep_going,
           const std::function<void(std::uint64_t now_ns)>& step);

  const LoopStats& stats() const { return stats_; }
  std::chrono::nanoseconds period() const { return period_; }

 private:
  std::chrono::nanoseconds period_;
  LoopStats stats_;
};

}  // namespace tweezers::runtime
