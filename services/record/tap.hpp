#pragma once
// One recorded topic: an observer's reader (runtime/observer.hpp: best effort on the
// reliable roles, small topics by the transport, no deadline, no liveliness tracking)
// whose samples are serialised to CDR straight out of the middleware's loan into a
// RecordQueue slot, in the delivery thread, and handed to the writer thread. Nothing
// here waits: with no free slot the sample is dropped and counted.
#include <atomic>
#include <cstdint>
#include <memory>

#include "common/clock.hpp"
#include "runtime/node.hpp"
#include "runtime/observer.hpp"
#include "services/record/catalog.hpp"
#include "services/record/cdr.hpp"
#include "services/record/record_queue.hpp"

namespace tweezers::record {

struct TapCounters {
  std::atomic<std::uint64_t> taken{0};
  std::atomic<std::uint64_t> dropped{0};  // no free slot
  std::atomic<std::uint64_t> skipped{0};  // --frames every:N / none
  std::atomic<std::uint64_t> failed{0};   // did not serialise
  // camera/frame only: gaps in frame_seq, frames the middleware lost before the
  // recorder saw them (best effort; the frame writer's pool overwritten before the copy
  // out of it), not the recorder's drops. Other topics' sequences skip by design (a
  // tracker answers some frames, status follows commands). A frame_seq that goes back
  // (the camera restarted) starts counting afresh.
  std::atomic<std::uint64_t> lost{0};
};

class TapBase {
 public:
  virtual ~TapBase() = default;
  virtual void stop() = 0;
  TapCounters counters;
  const TopicInfo* info = nullptr;
};

template <class PST>
class Tap final : public TapBase {
 public:
  using Sample = typename PST::type;
  // every: record one frame in every (frame_seq % every == 0); 1 records all.
  Tap(runtime::Node& node, const TopicInfo& topic, std::uint16_t channel, RecordQueue& queue,
      std::uint64_t every)
      : reader_(node.make_reader<PST>(topic.topic, topic.role, overrides(topic))),
        queue_(queue),
        channel_(channel),
        every_(every == 0 ? 1 : every),
        large_(topic.kind == TopicKind::kFrame),
        dropped_counter_(node.counter(std::string("record.dropped.") + topic.topic)) {
    info = &topic;
    callback_ = reader_.on_data([this] { drain(); });
  }
  ~Tap() override { stop(); }
  void stop() override { callback_.clear(); }

 private:
  static runtime::EntityOverrides overrides(const TopicInfo& topic) {
    runtime::EntityOverrides o = runtime::observer_overrides(topic.topic, topic.role,
                                                             /*every_sample=*/false,
                                                             /*track_liveliness=*/false);
    o.deadline = std::chrono::nanoseconds(0);  // whatever the writers offer
    if (topic.kind != TopicKind::kFrame) o.depth = 64;
    return o;
  }
  void drain() noexcept {
    constexpr int kBatch = 8;
    while (reader_.take_loaned([this](const Sample& s, const auto&) { on_sample(s); }, kBatch) ==
           kBatch) {
    }
  }
  void on_sample(const Sample& s) noexcept {
    const Stamps st = stamps_of(s);
    if (large_ && st.has_sequence) {
      if (seen_any_ && st.sequence > last_seq_ + 1) {
        counters.lost.fetch_add(st.sequence - last_seq_ - 1, std::memory_order_relaxed);
      }
      seen_any_ = true;
      last_seq_ = st.sequence;
    }
    if (large_ && every_ > 1 && st.sequence % every_ != 0) {
      counters.skipped.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    Slot* slot = queue_.acquire(large_);
    if (slot == nullptr) {
      counters.dropped.fetch_add(1, std::memory_order_relaxed);
      dropped_counter_.add();
      return;
    }
    if (!to_cdr(type_, s, slot->data.data(), slot->data.size(), slot->size)) {
      queue_.abandon(slot);
      counters.failed.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    const std::uint64_t t = st.time_ns != 0 ? st.time_ns : common::monotonic_ns();
    slot->channel = channel_;
    slot->log_time = t;
    slot->publish_time = t;
    slot->sequence = static_cast<std::uint32_t>(st.has_sequence ? st.sequence : own_seq_);
    ++own_seq_;
    counters.taken.fetch_add(1, std::memory_order_relaxed);
    queue_.commit(slot);
  }

  runtime::Reader<PST> reader_;
  RecordQueue& queue_;
  std::uint16_t channel_;
  std::uint64_t every_;
  bool large_;
  runtime::NamedCounter& dropped_counter_;
  PST type_;
  std::uint64_t own_seq_ = 0;
  std::uint64_t last_seq_ = 0;
  bool seen_any_ = false;
  runtime::DataCallback callback_;  // last: stops before the rest goes
};

}  // namespace tweezers::record
