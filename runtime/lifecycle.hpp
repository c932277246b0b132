#pragma once
// A node's life, run by a host, after ros2_control's lifecycle components: the host owns
// the DDS node, the system/trial reader, the state lock, the delivery callbacks and the
// loop with its waits; a node supplies the hooks and holds no thread of its own.
//
//   configure(node)     once: its readers and writers on the host's Node
//   activate(host)      once: which readers it answers (host.answer), diagnostics
//   reset(trial)        each system/trial message (a trial starts or stops), under the lock
//   on_sample           the functions given to answer(): each sample of that reader, in
//                       Fast DDS's delivery thread, under the lock (a sample the node's
//                       own write delivered in-process: once that hook returns)
//   tick(lock, now)     the host's thread after each wait, under the lock; says when next
//   deactivate()        once, after the delivery callbacks have stopped
//
// The lock order of Reader::on_data is kept here: the host takes a delivery's samples
// before it locks, and a hook holding the lock must not call into an answered reader.
// Nothing waits in a delivery thread: a hook that needs a sample not yet there keeps what
// it has and finishes when that sample is delivered, or in tick().
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/clock.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/state_mutex.hpp"

namespace tweezers::runtime {

class LifecycleHost;

class LifecycleNode {
 public:
  virtual ~LifecycleNode() = default;
  virtual void configure(Node& node) = 0;
  virtual void activate(LifecycleHost& host) = 0;
  virtual void reset(const msgs::TrialControl& trial) = 0;
  // Pace::kEvents: nanoseconds the host waits for system/trial before the next tick.
  // Pace::kPeriodic: the absolute time (common::monotonic_ns) of the next tick.
  // The hook may release the lock to wait in this thread (the host's, never a delivery
  // thread) and may return with it released.
  virtual std::uint64_t tick(StateLock& lock, std::uint64_t now_ns) = 0;
  virtual void deactivate() {}
};

// How a delivery takes its reader's samples before the lock: each one (a lock per
// sample), the newest only, or loaned (zero copy, up to LifecycleOptions::loaned_batch).
enum class Take { kEach, kLatest, kLoaned };

struct LifecycleOptions {
  enum class Pace {
    kEvents,    // wake on system/trial or when tick() said
    kPeriodic,  // sleep until the time tick() said, then poll system/trial: a device's clock
  };
  Pace pace = Pace::kEvents;
  std::chrono::nanoseconds first_wait{std::chrono::milliseconds(100)};  // kEvents
  // A delivery takes system/trial (reset) before its samples, so a trial's start applies
  // to the first sample that follows it (the tracker, the servo).
  bool trials_before_samples = true;
  int loaned_batch = 4;
};

class LifecycleHost {
 public:
  // The longest the host's thread waits at once, so a shutdown is seen within it.
  static constexpr std::chrono::milliseconds kLongestWait{100};

  LifecycleHost(NodeOptions options, common::Logger& log, ShutdownSignal& shutdown,
                LifecycleOptions lifecycle = {});
  LifecycleHost(const LifecycleHost&) = delete;
  LifecycleHost& operator=(const LifecycleHost&) = delete;

  // configure, activate, the loop until shutdown, deactivate. The node must outlive the
  // host's Node's entities it made, and be destroyed before the host.
  int run(LifecycleNode& node);

  Node& node() noexcept { return node_; }
  const ShutdownSignal& shutdown() const noexcept { return shutdown_; }

  // From activate(): on_sample(sample) or on_sample(sample, taken_ns) runs for each sample
  // of reader (as take says) in the delivery thread, under the state lock, after the
  // system/trial messages waiting (LifecycleOptions::trials_before_samples).
  template <Take kTake, class PubSubType, class Fn>
  void answer(Reader<PubSubType>& reader, Fn on_sample) {
    auto a = std::make_unique<AnswerOf<kTake, PubSubType, Fn>>(*this, reader, std::move(on_sample));
    auto* raw = a.get();
    answers_.push_back(std::move(a));
    callbacks_.push_back(reader.on_data([raw] { raw->deliver(); }));
  }

  // Under the state lock: reset() for each system/trial message waiting. True if any.
  bool take_trials();

 private:
  // One answered reader. A delivery in the thread that already holds the state lock is
  // the node's own write delivered in-process to its own reader (composed nodes closing a
  // loop inside one write): its samples are taken at once, like any delivery's, and
  // answered once the hook that wrote them returns (drain_deferred), in a loop instead of
  // a recursion through the writes, and without locking twice.
  struct Answer {
    virtual ~Answer() = default;
    virtual void answer_pending() = 0;  // under the lock
    bool queued = false;
  };
  template <Take kTake, class PubSubType, class Fn>
  struct AnswerOf final : Answer {
    using Sample = typename PubSubType::type;
    AnswerOf(LifecycleHost& h, Reader<PubSubType>& r, Fn f)
        : host(h), reader(r), fn(std::move(f)) {}
    void deliver() {
      if (host.mutex_.held_by_this_thread()) {
        take_each([this](const Sample& s, std::uint64_t t) { pending.emplace_back(s, t); });
        if (next < pending.size() && !queued) {
          queued = true;
          host.deferred_.push_back(this);
          host.any_deferred_.store(true, std::memory_order_relaxed);
        }
        return;
      }
      take_each([this](const Sample& s, std::uint64_t t) { host.locked_sample(fn, s, t); });
    }
    void answer_pending() override {
      // A copy out: the answer may defer more samples here, moving the vector.
      while (next < pending.size()) {
        const std::pair<Sample, std::uint64_t> item = pending[next++];
        host.answer_locked(fn, item.first, item.second);
      }
      pending.clear();
      next = 0;
    }
    template <class Each>
    void take_each(Each&& each) {
      if constexpr (kTake == Take::kLoaned) {
        reader.take_loaned([&](const Sample& s, const auto&) { each(s, common::monotonic_ns()); },
                           host.lifecycle_.loaned_batch);
      } else if constexpr (kTake == Take::kLatest) {
        Sample s;
        if (reader.take_latest(s)) each(s, common::monotonic_ns());
      } else {
        Sample s;
        while (reader.take(s)) each(s, common::monotonic_ns());
      }
    }
    LifecycleHost& host;
    Reader<PubSubType>& reader;
    Fn fn;
    std::vector<std::pair<Sample, std::uint64_t>> pending;  // deferred, with their take time
    std::size_t next = 0;
  };

  template <class Fn, class Sample>
  void locked_sample(Fn& fn, const Sample& s, std::uint64_t taken_ns) {
    std::lock_guard lock(mutex_);
    answer_locked(fn, s, taken_ns);
    drain_deferred();
  }
  template <class Fn, class Sample>
  void answer_locked(Fn& fn, const Sample& s, std::uint64_t taken_ns) {
    if (lifecycle_.trials_before_samples) take_trials();
    if constexpr (std::is_invocable_v<Fn&, const Sample&, std::uint64_t>) {
      fn(s, taken_ns);
    } else {
      fn(s);
    }
  }
  // Under the lock: the samples deferred by deliveries inside the hook that just ran.
  void drain_deferred();
  void loop(LifecycleNode& node);

  LifecycleOptions lifecycle_;
  ShutdownSignal& shutdown_;
  Node node_;
  std::optional<Reader<msgs::TrialControlPubSubType>> trials_;
  LifecycleNode* current_ = nullptr;
  // Guards the node's state between the delivery threads and the host's thread.
  StateMutex mutex_;
  std::vector<Answer*> deferred_;  // under mutex_
  // deferred_ is not empty. Read without the lock by the host's thread after tick(): only a
  // thread holding the lock defers, and any other such thread drains before it lets go.
  std::atomic<bool> any_deferred_{false};
  std::vector<std::unique_ptr<Answer>> answers_;
  std::vector<DataCallback> callbacks_;  // after answers_: they go first
};

}  // namespace tweezers::runtime
