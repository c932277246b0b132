#pragma once
// A camera source's SourceHealth as the node's diagnostics counters (grabber.camera_*),
// and the moments its fault goes up or down, which the node publishes at once rather
// than at the next 1 Hz diagnostics sample.
#include "runtime/node.hpp"
#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

class SourceHealthCounters {
 public:
  SourceHealthCounters(runtime::Node& node, const SourceHealth& h)
      : h_(h),
        fault_(node.counter("grabber.camera_fault")),
        faults_(node.counter("grabber.camera_faults")),
        reconnects_(node.counter("grabber.camera_reconnects")),
        reconnect_failures_(node.counter("grabber.camera_reconnect_failures")),
        incomplete_(node.counter("grabber.camera_incomplete")),
        lost_(node.counter("grabber.camera_lost_frames")),
        timeouts_(node.counter("grabber.camera_timeouts")) {}

  // Copies the source's counts; true when the fault went up or down since the last call.
  bool update() noexcept {
    const auto copy = [](const std::atomic<std::uint64_t>& from, runtime::NamedCounter& to) {
      to.value.store(from.load(std::memory_order_relaxed), std::memory_order_relaxed);
    };
    copy(h_.fault, fault_);
    copy(h_.faults, faults_);
    copy(h_.reconnects, reconnects_);
    copy(h_.reconnect_failures, reconnect_failures_);
    copy(h_.incomplete, incomplete_);
    copy(h_.lost, lost_);
    copy(h_.timeouts, timeouts_);
    const bool fault = fault_.get() != 0;
    const bool changed = fault != last_fault_;
    last_fault_ = fault;
    return changed;
  }
  bool fault() const noexcept { return last_fault_; }

 private:
  const SourceHealth& h_;
  runtime::NamedCounter &fault_, &faults_, &reconnects_, &reconnect_failures_, &incomplete_, &lost_,
      &timeouts_;
  bool last_fault_ = false;
};

}  // namespace tweezers::frame_grabber
