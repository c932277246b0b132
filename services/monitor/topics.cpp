#include "services/monitor/topics.hpp"
#include "services/runtime/observer.hpp"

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
  Watch* raw = w.get();
  const int batch = depth.value_or(8);
  // Read in the delivery thread: one wake-up per sample instead of two (the monitor
  // shares the pipeline's CPUs). Arrival is stamped as the sample is taken.
  w->callback = reader->on_data([this, reader = reader.get(), raw, on_sample, batch] {
    while (reader->take_loaned(
               [&](const Sample& s, const auto&) {
                 arrived(*raw, common::monotonic_ns());
                 on_sample(s);
               },
               batch) == batch) {
    }
  });
  watches_.push_back(std::move(w));
}

TopicWatchers::TopicWatchers(runtime::Node& node, const MonitorConfig& config, const Taps& taps)
    : config_(config), taps_(taps) {
  const int depth = config.reader_depth;
  // Frames keep the profile's depth: each held frame may be 1.3 MB off data-sharing.
  watch<msgs::FramePubSubType>(node, topics::kFrame, Role::kFrames, std::nullopt,
                               [this](const msgs::Frame& f) {
                                 const TraceStamps t = stamps_of(f.trace());
                                 if (taps_.frame) taps_.frame(f);
                                 std::lock_guard lock(stages_mutex_);
                                 stages_.on_frame(t);
                               });
  watch<msgs::FeaturesPubSubType>(node, topics::kFeatures, Role::kFeatures, depth,
                                  [this](const msgs::Features& f) {
                                    const TraceStamps t = stamps_of(f.trace());
                                    if (taps_.features) taps_.features(f);
                                    std::lock_guard lock(stages_mutex_);
                                    stages_.on_features(t);
                                  });
  watch<msgs::JointCommandPubSubType>(node, topics::kJointCommand, Role::kCommand, depth,
                                      [this](const msgs::JointCommand& c) {
                                        const TraceStamps t = stamps_of(c.trace());
                                        std::lock_guard lock(stages_mutex_);
                                        stages_.on_command(t);
                                      });
  watch<msgs::JointStatePubSubType>(node, topics::kJointState, Role::kState, depth,
                                    [this](const msgs::JointState& s) {
                                      const TraceStamps t = stamps_of(s.last_applied());
                                      std::lock_guard lock(stages_mutex_);
                                      stages_.on_applied(t);
                                    });
  watch<msgs::ServoStatusPubSubType>(node, topics::kServoStatus, Role::kStatus, depth,
                                     [this](const msgs::ServoStatus& s) {
                                       if (taps_.servo_status) taps_.servo_status(s);
                                     });
  watch<msgs::GroundTruthPubSubType>(node, topics::kGroundTruth, Role::kStatus, depth,
                                     [this](const msgs::GroundTruth& g) {
                                       if (taps_.ground_truth) taps_.ground_truth(g);
                                     });
  watch<msgs::DiagnosticsPubSubType>(node, topics::kDiagnostics, Role::kDiagnostics, depth,
                                     [this](const msgs::Diagnostics& d) {
                                       NodeReport n = node_report(d, common::monotonic_ns());
                                       std::lock_guard lock(nodes_mutex_);
                                       nodes_[n.node] = std::move(n);
                                     });
}

TopicWatchers::~TopicWatchers() {
  for (auto& w : watches_) w->callback.clear();
}

void TopicWatchers::arrived(Watch& w, std::uint64_t now_ns) {
  std::lock_guard lock(w.mutex);
  w.gaps.on_sample(now_ns);
}

std::vector<TopicInput> TopicWatchers::topics() {
  std::vector<TopicInput> out;
  for (auto& w : watches_) {
    TopicInput in;
    in.topic = w->topic;
    const runtime::TopicHealth& h = *w->health;
    in.counters.samples = h.samples.load();
    in.counters.deadline_missed = h.deadline_missed.load();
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
