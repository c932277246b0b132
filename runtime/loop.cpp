#include "runtime/loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "common/clock.hpp"

namespace tweezers::runtime {

bool apply_realtime(const RealtimeOptions& o, common::Logger& log) {
  bool ok = true;
  if (o.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    log.warn(
        "mlockall failed (%s): memory stays pageable; raise RLIMIT_MEMLOCK "
        "(LimitMEMLOCK=infinity in the systemd unit) to lock it",
        std::strerror(errno));
    ok = false;
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (rc != 0) {
      log.warn("cannot pin to CPU %d (%s): running unpinned", o.cpu, std::strerror(rc));
      ok = false;
    }
  }
  if (o.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = o.fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc != 0) {
      log.warn(
          "SCHED_FIFO priority %d not permitted (%s): running with normal scheduling; "
          "grant CAP_SYS_NICE or an rtprio limit (LimitRTPRIO in the systemd unit)",
          o.fifo_priority, std::strerror(rc));
      ok = false;
    }
  }
  return ok;
}

void LoopStats::record(std::uint64_t lateness_ns, bool overrun) noexcept {
  std::size_t bucket = static_cast<std::size_t>(lateness_ns / 1000);
  if (bucket >= kBuckets) bucket = kBuckets - 1;
  buckets_[bucket].fetch_add(1, std::memory_order_relaxed);
  export_buckets_[common::latency_bucket(lateness_ns)].fetch_add(1, std::memory_order_relaxed);
  sum_ns_.fetch_add(lateness_ns, std::memory_order_relaxed);
  iterations_.fetch_add(1, std::memory_order_relaxed);
  if (overrun) overruns_.fetch_add(1, std::memory_order_relaxed);
  std::uint64_t prev = max_ns_.load(std::memory_order_relaxed);
  while (lateness_ns > prev && !max_ns_.compare_exchange_weak(prev, lateness_ns)) {
  }
}

double LoopStats::lateness_percentile_us(double q) const noexcept {
  const std::uint64_t total = iterations_.load();
  if (total == 0) return 0.0;
  const auto target = static_cast<std::uint64_t>(q * static_cast<double>(total));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBuckets; ++i) {
    seen += buckets_[i].load(std::memory_order_relaxed);
    if (seen > target) return static_cast<double>(i) + 1.0;  // upper edge of the bucket
  }
  return static_cast<double>(kBuckets);
}

PeriodicLoop::PeriodicLoop(std::chrono::nanoseconds period) : period_(period) {
  stats_.set_period_us(static_cast<double>(period.count()) / 1e3);
}

void PeriodicLoop::run(const std::function<bool()>& keep_going,
                       const std::function<void(std::uint64_t)>& step) {
  const auto period = static_cast<std::uint64_t>(period_.count());
  std::uint64_t next = common::monotonic_ns() + period;
  while (keep_going()) {
    common::sleep_until_ns(next);
    const std::uint64_t now = common::monotonic_ns();
    step(now);
    const std::uint64_t done = common::monotonic_ns();
    const bool overrun = done > next + period;
    stats_.record(now > next ? now - next : 0, overrun);
    next += period;
    if (done > next) {
      // Skip the ticks the step ran over instead of bursting to catch up.
      next += ((done - next) / period + 1) * period;
    }
  }
}

}  // namespace tweezers::runtime
