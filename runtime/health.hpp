#pragma once
// Per-topic health counters, filled by the DDS listeners of each writer and reader and
// by the take path, read by the diagnostics publisher. Counters are atomics so the
// listener threads and the node's loop never take a lock on the data path.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace tweezers::runtime {

struct TopicHealth {
  std::string topic;
  bool is_writer = false;
  std::atomic<std::uint64_t> samples{0};          // written or taken
  std::atomic<std::uint64_t> deadline_missed{0};  // offered (writer) or requested (reader)
  std::atomic<std::uint64_t> liveliness_lost{0};  // writer: we lost it; reader: a writer died
  std::atomic<std::uint64_t> liveliness_changes{0};
  std::atomic<std::uint64_t> samples_lost{0};      // reader: gaps seen by DDS
  std::atomic<std::uint64_t> malformed{0};         // reader: failed to deserialize or broke a bound
  std::atomic<std::uint64_t> incompatible_qos{0};  // remote endpoints refused for their QoS
  std::atomic<std::int32_t> alive_writers{0};      // reader: writers currently alive
  std::atomic<std::int32_t> matched{0};            // matched remote endpoints

  // Deadline misses from the gaps between samples, where no DDS timer counts them
  // (NodeOptions::sample_timers off): a gap of g is floor(g / gap_deadline_ns) misses in
  // deadline_missed, counted when the gap ends. Set gap_deadline_ns before the first sample;
  // 0 counts nothing. t_ns is a system-clock time (a reader's reception time, a writer's
  // write), the clock Fast DDS stamps receptions with.
  std::int64_t gap_deadline_ns = 0;
  void count_gap(std::int64_t t_ns) noexcept {
    if (gap_deadline_ns <= 0) return;
    const std::int64_t prev = last_sample_ns.exchange(t_ns, std::memory_order_relaxed);
    if (prev > 0 && t_ns - prev > gap_deadline_ns) {
      deadline_missed.fetch_add(static_cast<std::uint64_t>((t_ns - prev) / gap_deadline_ns),
                                std::memory_order_relaxed);
    }
  }
  // deadline_missed with a silence still going on at now_ns counted too, as a DDS deadline
  // timer would have counted it by now: a writer that stopped for good shows its misses
  // in the diagnostics while it is silent, not only once it writes again.
  std::uint64_t deadline_missed_at(std::int64_t now_ns) const noexcept;
  std::atomic<std::int64_t> last_sample_ns{0};
  // The highest deadline_missed_at reported, so that a gap ending between the two loads
  // above never makes the reported count go back.
  mutable std::atomic<std::uint64_t> deadline_missed_reported{0};
};

// The clock of TopicHealth::count_gap, in ns.
std::int64_t gap_clock_ns() noexcept;

// Polls until the entity has at least n matched remote endpoints; false on timeout.
bool wait_until_matched(const TopicHealth& health, int n, std::chrono::milliseconds timeout);

struct TopicHealthSnapshot {
  std::string topic;
  bool is_writer;
  std::uint64_t samples, deadline_missed, liveliness_lost, liveliness_changes, samples_lost,
      malformed;
  std::int32_t alive_writers, matched;
};

// A named event counter of a node (commands rejected, frames dropped, ...).
struct NamedCounter {
  std::string name;
  std::atomic<std::uint64_t> value{0};
  void add(std::uint64_t n = 1) noexcept { value.fetch_add(n, std::memory_order_relaxed); }
  std::uint64_t get() const noexcept { return value.load(std::memory_order_relaxed); }
};

class HealthRegistry {
 public:
  // References stay valid for the registry's life (deque never moves its elements).
  TopicHealth& add_topic(const std::string& topic, bool is_writer);
  NamedCounter& counter(const std::string& name);  // created on first use (start-up only)

  std::vector<TopicHealthSnapshot> topics() const;
  std::vector<std::pair<std::string, std::uint64_t>> counters() const;

 private:
  mutable std::mutex mutex_;
  std::deque<TopicHealth> topics_;
  std::deque<NamedCounter> counters_;
};

}  // namespace tweezers::runtime
