#include "services/monitor/topics.hpp"
#include "runtime/observer.hpp"

#include <time.h>

#include <algorithm>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"

namespace tweezers::monitor {

namespace {

namespace topics = runtime::topics;
using runtime::Role;

TraceStamps stamps_of(const msgs::Trace& t) {
  return {t.frame_seq(),       t.exposure_ns(),    t.frame_pub_ns(),
          t.features_pub_ns(), t.command_pub_ns(), t.applied_ns()};
}

NodeReport node_report(const msgs::Diagnostics& d, std::uint64_t received_ns) {
  NodeReport n;
  n.node = d.node().to_string();
  n.stamp_ns = d.stamp_ns();
  n.received_ns = received_ns;
  n.loop_iterations = d.loop_iterations();
  n.loop_overruns = d.loop_overruns();
  n.loop_period_us = d.loop_period_us();
  n.loop_lateness_p99_us = d.loop_lateness_p99_us();
  n.loop_lateness_max_us = d.loop_lateness_max_us();
  std::copy(d.loop_lateness_buckets().begin(), d.loop_lateness_buckets().end(),
            n.loop_lateness_buckets.begin());
  n.loop_lateness_sum_s = d.loop_lateness_sum_s();
  for (const auto& h : d.topics()) {
    NodeTopicHealth t = split_endpoint(h.topic().to_string());
    t.samples = h.samples();
    t.deadline_missed = h.deadline_missed();
    t.liveliness_lost = h.liveliness_lost();
    t.liveliness_changes = h.liveliness_changes();
    t.samples_lost = h.samples_lost();
    t.malformed = h.malformed();
    n.topics.push_back(std::move(t));
  }
  for (const auto& c : d.counters()) n.counters.emplace_back(c.name().to_string(), c.value());
  return n;
}

std::int64_t realtime_ns() noexcept {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec;
}

// The DDS reception time (CLOCK_REALTIME) on the process's time base; 0 when it is not
// stamped or not plausible (a step of the wall clock). The two clocks are read between
// two reads of the time base, and again if the thread was preempted in between, so the
// mapping is off by at most a few microseconds, not by a preemption.
std::uint64_t received_on_time_base(const eprosima::fastdds::dds::SampleInfo& info) noexcept {
  const std::int64_t received = info.reception_timestamp.to_ns();
  if (received <= 0) return 0;
  constexpr std::uint64_t kTightNs = 20'000;
  std::uint64_t before = 0, after = 0;
  std::int64_t wall = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    before = common::monotonic_ns();
    wall = realtime_ns();
    after = common::monotonic_ns();
    if (after - before <= kTightNs) break;
  }
  const std::uint64_t now = before + (after - before) / 2;
  const std::int64_t age = wall - received;
  constexpr std::int64_t kPlausibleNs = 10'000'000'000LL;
  if (age < 0 || age > kPlausibleNs || static_cast<std::uint64_t>(age) >= now) return 0;
  return now - static_cast<std::uint64_t>(age);
}

}  // namespace

template <class PST, class OnSample>
void TopicWatchers::watch(runtime::Node& node, const std::string& topic, Role role,
                          std::optional<int> depth, OnSample on_sample) {
  using Sample = typename PST::type;
  const TopicDeadline* d = config_.find(topic);
  // The same deadline the writers offer (a zero duration: none), or DDS would refuse them.
  // An observer's reader (runtime/observer.hpp): small topics by the transport, best
  // effort on the reliable roles; the monitor reports liveliness, so it tracks it.
  runtime::EntityOverrides o = runtime::observer_overrides(topic, role, /*every_sample=*/false,
                                                           /*track_liveliness=*/true);
  // The same deadline the writers offer (a zero duration: none), or DDS would refuse them.
  o.deadline = std::chrono::nanoseconds(d != nullptr ? d->deadline_ns : 0);
  o.depth = depth;
  auto reader = std::make_shared<runtime::Reader<PST>>(node.make_reader<PST>(topic, role, o));
  readers_.push_back(reader);
  auto w = std::make_unique<Watch>();
  w->topic = topic;
  w->health = &reader->health();
  w->gaps = GapTracker(d != nullptr ? d->deadline_ns : 0);
  w->miss_index = misses_.index_of(topic);
  Watch* raw = w.get();
  const int batch = depth.value_or(8);
  // Read in the delivery thread: one wake-up per sample instead of two (the monitor
  // shares the pipeline's CPUs). Arrival is stamped as the sample is taken, and again
  // once the monitor is done with it (a miss's cause: the reader busy).
  w->callback = reader->on_data([this, reader = reader.get(), raw, on_sample, batch] {
    while (reader->take_loaned(
               [&](const Sample& s, const eprosima::fastdds::dds::SampleInfo& info) {
                 SampleStamps t;
                 t.taken_ns = common::monotonic_ns();
                 t.received_ns = std::min(received_on_time_base(info), t.taken_ns);
                 t.written_ns = on_sample(s);
                 t.done_ns = common::monotonic_ns();
                 arrived(*raw, t);
               },
               batch) == batch) {
    }
  });
  watches_.push_back(std::move(w));
}

TopicWatchers::TopicWatchers(runtime::Node& node, const MonitorConfig& config, MissLog& misses,
                             const Taps& taps)
    : config_(config), misses_(misses), taps_(taps) {
  const int depth = config.reader_depth;
  // Frames keep the profile's depth: each held frame may be 1.3 MB off data-sharing.
  watch<msgs::FramePubSubType>(node, topics::kFrame, Role::kFrames, std::nullopt,
                               [this](const msgs::Frame& f) {
                                 const TraceStamps t = stamps_of(f.trace());
                                 if (taps_.frame) taps_.frame(f);
                                 std::lock_guard lock(stages_mutex_);
                                 stages_.on_frame(t);
                                 return t.frame_pub_ns;
                               });
  watch<msgs::FeaturesPubSubType>(node, topics::kFeatures, Role::kFeatures, depth,
                                  [this](const msgs::Features& f) {
                                    const TraceStamps t = stamps_of(f.trace());
                                    if (taps_.features) taps_.features(f);
                                    std::lock_guard lock(stages_mutex_);
                                    stages_.on_features(t);
                                    return t.features_pub_ns;
                                  });
  watch<msgs::JointCommandPubSubType>(node, topics::kJointCommand, Role::kCommand, depth,
                                      [this](const msgs::JointCommand& c) {
                                        const TraceStamps t = stamps_of(c.trace());
                                        std::lock_guard lock(stages_mutex_);
                                        stages_.on_command(t);
                                        return t.command_pub_ns;
                                      });
  watch<msgs::JointStatePubSubType>(node, topics::kJointState, Role::kState, depth,
                                    [this](const msgs::JointState& s) {
                                      const TraceStamps t = stamps_of(s.last_applied());
                                      std::lock_guard lock(stages_mutex_);
                                      stages_.on_applied(t);
                                      return static_cast<std::uint64_t>(s.stamp_ns());
                                    });
  watch<msgs::ServoStatusPubSubType>(node, topics::kServoStatus, Role::kStatus, depth,
                                     [this](const msgs::ServoStatus& s) {
                                       if (taps_.servo_status) taps_.servo_status(s);
                                       return static_cast<std::uint64_t>(s.stamp_ns());
                                     });
  watch<msgs::GroundTruthPubSubType>(
      node, topics::kGroundTruth, Role::kStatus, depth, [this](const msgs::GroundTruth& g) {
        misses_.on_trial(g.trial_id(), g.outcome() == msgs::OUTCOME_RUNNING,
                         common::monotonic_ns());
        if (taps_.ground_truth) taps_.ground_truth(g);
        return std::uint64_t{0};
      });
  watch<msgs::DiagnosticsPubSubType>(node, topics::kDiagnostics, Role::kDiagnostics, depth,
                                     [this](const msgs::Diagnostics& d) {
                                       NodeReport n = node_report(d, common::monotonic_ns());
                                       std::lock_guard lock(nodes_mutex_);
                                       nodes_[n.node] = std::move(n);
                                       return static_cast<std::uint64_t>(d.stamp_ns());
                                     });
}

TopicWatchers::~TopicWatchers() {
  for (auto& w : watches_) w->callback.clear();
}

void TopicWatchers::arrived(Watch& w, SampleStamps stamps) {
  std::lock_guard lock(w.mutex);
  w.gaps.on_sample(stamps.taken_ns);
  if (const auto miss = attribute_gap(w.last, stamps, w.gaps.deadline_ns())) {
    misses_.record(w.miss_index, *miss);
  }
  w.last = stamps;
}

std::vector<TopicInput> TopicWatchers::topics() {
  std::vector<TopicInput> out;
  for (auto& w : watches_) {
    TopicInput in;
    in.topic = w->topic;
    const runtime::TopicHealth& h = *w->health;
    in.counters.samples = h.samples.load();
    in.counters.deadline_missed = h.deadline_missed_at(runtime::gap_clock_ns());
    in.counters.liveliness_lost = h.liveliness_lost.load();
    in.counters.liveliness_changes = h.liveliness_changes.load();
    in.counters.samples_lost = h.samples_lost.load();
    in.counters.malformed = h.malformed.load();
    in.counters.incompatible_qos = h.incompatible_qos.load();
    in.counters.alive_writers = h.alive_writers.load();
    in.counters.matched = h.matched.load();
    {
      std::lock_guard lock(w->mutex);
      in.gaps = w->gaps;
    }
    out.push_back(std::move(in));
  }
  return out;
}

void TopicWatchers::with_stages(const std::function<void(StageLatencies&)>& fn) {
  std::lock_guard lock(stages_mutex_);
  fn(stages_);
}

std::vector<NodeReport> TopicWatchers::nodes() {
  std::lock_guard lock(nodes_mutex_);
  std::vector<NodeReport> out;
  for (const auto& [name, n] : nodes_) out.push_back(n);
  return out;
}

}  // namespace tweezers::monitor
