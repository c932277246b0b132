#include "runtime/health.hpp"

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
  for (const auto& h : topics_) {
    out.push_back({h.topic, h.is_writer, h.samples.load(), h.deadline_missed.load(),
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
