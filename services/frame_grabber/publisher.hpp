#pragma once
// Publishing at a configured rate without DDS in the way of testing: the decisions
// about a frame slot (how many were skipped, whether a frame was late) are plain data.
#include <cstdint>

namespace tweezers::frame_grabber {

// Frame slots at a fixed period from a start time. A grab that ends after its slot's
// end is late; whole slots that passed without a frame are dropped.
class SlotClock {
 public:
  SlotClock(std::uint64_t start_ns, std::uint64_t period_ns)
      : start_(start_ns), period_(period_ns) {}

  struct Outcome {
    std::uint64_t dropped = 0;       // slots skipped since the previous frame
    bool late = false;               // this frame ended after its own slot
    std::uint64_t next_slot_ns = 0;  // when the next grab should start
  };

  // A frame grabbed for the current slot finished at done_ns.
  Outcome finish(std::uint64_t done_ns) noexcept {
    Outcome o;
    const std::uint64_t slot_end = start_ + (slot_ + 1) * period_;
    o.late = done_ns > slot_end;
    // The next slot is the first one that has not started yet.
    std::uint64_t next = slot_ + 1;
    if (done_ns > start_ + next * period_) {
      const std::uint64_t now_slot = (done_ns - start_) / period_;
      o.dropped = now_slot - slot_;
      next = now_slot + 1;
    }
    slot_ = next;
    o.next_slot_ns = start_ + slot_ * period_;
    return o;
  }
  std::uint64_t slot() const noexcept { return slot_; }

 private:
  std::uint64_t start_;
  std::uint64_t period_;
  std::uint64_t slot_ = 0;
};

}  // namespace tweezers::frame_grabber
