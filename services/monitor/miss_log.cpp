#include "services/monitor/miss_log.hpp"

#include <algorithm>

namespace tweezers::monitor {

namespace {

double ms_between(std::uint64_t earlier, std::uint64_t later) noexcept {
  if (earlier == 0) return -1.0;
  if (later >= earlier) return static_cast<double>(later - earlier) / 1e6;
  return -static_cast<double>(earlier - later) / 1e6;
}

}  // namespace

MissLog::MissLog(std::vector<std::string> topics, std::uint64_t timer_floor_ns,
                 std::size_t recent_capacity, const StallLogs* stalls)
    : timer_floor_ns_(timer_floor_ns),
      stalls_(stalls),
      ring_(std::max<std::size_t>(1, recent_capacity)) {
  for (auto& t : topics) {
    TopicMisses m;
    m.topic = std::move(t);
    topics_.push_back(std::move(m));
  }
}

void MissLog::on_trial(std::uint64_t trial_id, bool running, std::uint64_t now_ns) noexcept {
  std::lock_guard lock(mutex_);
  if (trial_id != trial_id_) {
    if (trial_running_) trial_stop_ns_ = now_ns;  // its outcome never came: ended here
    trial_id_ = trial_id;
    trial_start_ns_ = now_ns;
    trial_running_ = running;
    return;
  }
  if (trial_running_ && !running) {
    trial_running_ = false;
    trial_stop_ns_ = now_ns;
  }
}

void MissLog::record(std::size_t topic, const GapMiss& miss) noexcept {
  // Outside the lock: the witness's logs take no lock. The gap ran from the last take
  // (the deadline before expired) to the next.
  const std::uint64_t deadline = miss.gap_ns - miss.excess_ns;
  const std::uint64_t from = miss.expired_ns - std::min(miss.expired_ns, deadline);
  const std::uint64_t stalled =
      stalls_ != nullptr ? stalls_->stalled_within(from, from + miss.gap_ns) : 0;
  std::lock_guard lock(mutex_);
  if (topic >= topics_.size()) return;
  const auto c = static_cast<std::size_t>(miss.cause);
  TopicMisses& t = topics_[topic];
  ++t.events[c];
  t.periods[c] += miss.periods;
  MissEvent e;
  e.topic = topic;
  e.cause = miss.cause;
  e.expired_ns = miss.expired_ns;
  e.gap_ms = static_cast<double>(miss.gap_ns) / 1e6;
  e.periods = miss.periods;
  e.excess_us = static_cast<double>(miss.excess_ns) / 1e3;
  e.within_timer_floor = miss.excess_ns <= timer_floor_ns_;
  if (e.within_timer_floor) ++t.within_timer_floor;
  e.stalled_us = static_cast<double>(stalled) / 1e3;
  e.machine_stall = stalled > 0 && stalled >= miss.excess_ns;
  if (e.machine_stall) {
    ++t.machine_stall;
    t.machine_stall_periods += miss.periods;
  }
  if (!e.within_timer_floor && !e.machine_stall) ++t.cell;
  e.trial_id = trial_id_;
  e.in_trial = trial_running_ && miss.expired_ns >= trial_start_ns_;
  if (e.in_trial) ++t.in_trial;
  e.since_start_ms = ms_between(trial_start_ns_, miss.expired_ns);
  e.since_stop_ms = ms_between(trial_stop_ns_, miss.expired_ns);
  if (e.gap_ms > t.longest.gap_ms) t.longest = e;
  ring_[next_] = e;
  next_ = (next_ + 1) % ring_.size();
  ++events_;
}

std::size_t MissLog::index_of(const std::string& topic) const noexcept {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].topic == topic) return i;
  }
  return topics_.size();
}

MissSummary MissLog::summary() const {
  std::lock_guard lock(mutex_);
  MissSummary s;
  s.timer_floor_us = static_cast<double>(timer_floor_ns_) / 1e3;
  if (stalls_ != nullptr) {
    s.stalls_watched = stalls_->running;
    s.stall_witness = stalls_->error;
    s.stalls = stalls_->stalls();
    s.longest_stall_ms = static_cast<double>(stalls_->longest_ns()) / 1e6;
  } else {
    s.stall_witness = "none";
  }
  s.topics = topics_;
  s.events_total = events_;
  const std::size_t kept = static_cast<std::size_t>(std::min<std::uint64_t>(events_, ring_.size()));
  for (std::size_t i = 0; i < kept; ++i) {
    s.recent.push_back(ring_[(next_ + ring_.size() - kept + i) % ring_.size()]);
  }
  return s;
}

}  // namespace tweezers::monitor
