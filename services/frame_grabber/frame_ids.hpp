#pragma once
// A camera's frame counter -> Frame.seq and lost frames. GigE Vision's 16-bit block id
// runs 1..65535 and wraps to 1 (0 is reserved); extended ids (GigE Vision 2) and USB3
// Vision ids are 64-bit and do not wrap. A counter that goes back (the camera restarted
// its count, or the grabber reconnected) continues seq without counting a loss.
#include <cstdint>

namespace tweezers::frame_grabber {

class FrameIdTracker {
 public:
  struct Step {
    std::uint64_t seq = 0;   // monotonic: never repeats, never goes back
    std::uint64_t lost = 0;  // ids skipped since the previous frame
    bool restarted = false;  // the counter went back: no loss counted
  };

  // wraps_16_bit: a GigE Vision camera without extended ids (an id above 65535 turns it off).
  explicit FrameIdTracker(bool wraps_16_bit) noexcept : wrap16_(wraps_16_bit) {}

  Step next(std::uint64_t raw) noexcept {
    if (raw > kMax16) wrap16_ = false;
    Step s;
    if (!started_) {
      started_ = true;
      s.seq = next_seq_;
    } else {
      std::uint64_t delta = 0;
      // A jump forward by more than half the 16-bit range is a step back across the
      // wrap; by more than kMaxGap on 64-bit ids, a new count: neither is a loss.
      const std::uint64_t max_gap = wrap16_ ? kMax16 / 2 : kMaxGap;
      if (raw > last_raw_ && raw - last_raw_ <= max_gap) {
        delta = raw - last_raw_;
      } else if (wrap16_ && last_raw_ > kMax16 - kWrapWindow && raw < kWrapWindow) {
        delta = (kMax16 - last_raw_) + raw;  // 65535 -> 1 is one step: 0 is skipped
      }
      if (delta == 0) {
        s.restarted = true;
        s.seq = next_seq_;
      } else {
        s.lost = delta - 1;
        s.seq = next_seq_ + delta - 1;
      }
    }
    last_raw_ = raw;
    next_seq_ = s.seq + 1;
    return s;
  }

  // A new connection: its first frame continues seq with no loss counted.
  void rebase() noexcept { started_ = false; }

 private:
  static constexpr std::uint64_t kMax16 = 65535;
  static constexpr std::uint64_t kWrapWindow = 4096;  // a wrap, not a camera gone backwards
  static constexpr std::uint64_t kMaxGap = 1'000'000;
  bool wrap16_;
  bool started_ = false;
  std::uint64_t last_raw_ = 0;
  std::uint64_t next_seq_ = 0;
};

}  // namespace tweezers::frame_grabber
