#include "runtime/lifecycle.hpp"

#include <algorithm>

namespace tweezers::runtime {

LifecycleHost::LifecycleHost(NodeOptions options, common::Logger& log, ShutdownSignal& shutdown,
                             LifecycleOptions lifecycle)
    : lifecycle_(lifecycle), shutdown_(shutdown), node_(std::move(options), log) {}

int LifecycleHost::run(LifecycleNode& node) {
  node.configure(node_);
  trials_.emplace(node_.make_reader<msgs::TrialControlPubSubType>(topics::kTrial, Role::kEvents));
  current_ = &node;
  // The callbacks stop before anything they use goes, however run() ends.
  struct Stop {
    LifecycleHost& host;
    ~Stop() {
      host.callbacks_.clear();
      host.answers_.clear();
      host.current_ = nullptr;
    }
  } stop{*this};
  node.activate(*this);
  loop(node);
  callbacks_.clear();
  node.deactivate();
  return 0;
}

void LifecycleHost::loop(LifecycleNode& node) {
  const bool periodic = lifecycle_.pace == LifecycleOptions::Pace::kPeriodic;
  std::uint64_t next =
      periodic ? common::monotonic_ns() : static_cast<std::uint64_t>(lifecycle_.first_wait.count());
  while (!shutdown_.requested()) {
    if (periodic) {
      common::sleep_until_ns(next);
    } else {
      const auto longest = static_cast<std::uint64_t>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(kLongestWait).count());
      trials_->wait(std::chrono::nanoseconds(std::min(next, longest)));
    }
    StateLock lock(mutex_);
    take_trials();
    next = node.tick(lock, common::monotonic_ns());
    // A tick that let the lock go (the real-time sim, every millisecond) takes it back only
    // when something waits to be answered.
    if (!lock.owns_lock() && !any_deferred_.load(std::memory_order_relaxed)) continue;
    if (!lock.owns_lock()) lock.lock();
    drain_deferred();
  }
}

void LifecycleHost::drain_deferred() {
  while (!deferred_.empty()) {
    if (shutdown_.requested()) {
      // Stopping: what a loop inside the process still had to answer goes with it.
      for (Answer* a : deferred_) a->queued = false;
      deferred_.clear();
      any_deferred_.store(false, std::memory_order_relaxed);
      return;
    }
    Answer* a = deferred_.front();
    deferred_.erase(deferred_.begin());
    a->queued = false;
    a->answer_pending();
  }
  any_deferred_.store(false, std::memory_order_relaxed);
}

bool LifecycleHost::take_trials() {
  bool any = false;
  msgs::TrialControl trial;
  while (trials_->take(trial)) {
    any = true;
    current_->reset(trial);
  }
  return any;
}

}  // namespace tweezers::runtime
