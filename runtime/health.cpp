#include "runtime/health.hpp"

#include <algorithm>
#include <thread>

namespace tweezers::runtime {

bool wait_until_matched(const TopicHealth& health, int n, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (health.matched.load() < n) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::int64_t gap_clock_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::uint64_t TopicHealth::deadline_missed_at(std::int64_t now_ns) const noexcept {
  const std::int64_t last = last_sample_ns.load(std::memory_order_relaxed);
  std::uint64_t missed = deadline_missed.load(std::memory_order_relaxed);
  if (gap_deadline_ns > 0 && last > 0 && now_ns - last > gap_deadline_ns) {
    missed += static_cast<std::uint64_t>((now_ns - last) / gap_deadline_ns);
  }
  // A gap that ends counts at least what its silence showed: keeping the highest is exact
  // once it ends, and never decreasing before.
  std::uint64_t reported = deadline_missed_reported.load(std::memory_order_relaxed);
  while (missed > reported && !deadline_missed_reported.compare_exchange_weak(
                                  reported, missed, std::memory_order_relaxed)) {
  }
  return std::max(missed, reported);
}

TopicHealth& HealthRegistry::add_topic(const std::string& topic, bool is_writer) {
  std::lock_guard lock(mutex_);
  TopicHealth& h = topics_.emplace_back();
  h.topic = topic;
  h.is_writer = is_writer;
  return h;
}

NamedCounter& HealthRegistry::counter(const std::string& name) {
  std::lock_guard lock(mutex_);
  for (auto& c : counters_) {
    if (c.name == name) return c;
  }
  NamedCounter& c = counters_.emplace_back();
  c.name = name;
  return c;
}

std::vector<TopicHealthSnapshot> HealthRegistry::topics() const {
  std::lock_guard lock(mutex_);
  std::vector<TopicHealthSnapshot> out;
  out.reserve(topics_.size());
  const std::int64_t now = gap_clock_ns();
  for (const auto& h : topics_) {
    out.push_back({h.topic, h.is_writer, h.samples.load(), h.deadline_missed_at(now),
                   h.liveliness_lost.load(), h.liveliness_changes.load(), h.samples_lost.load(),
                   h.malformed.load(), h.alive_writers.load(), h.matched.load()});
  }
  return out;
}

std::vector<std::pair<std::string, std::uint64_t>> HealthRegistry::counters() const {
  std::lock_guard lock(mutex_);
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const auto& c : counters_) out.emplace_back(c.name, c.get());
  return out;
}

}  // namespace tweezers::runtime
