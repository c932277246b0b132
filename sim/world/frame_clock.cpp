#include "sim/world/frame_clock.hpp"

namespace tweezers::sim {

std::uint64_t FrameClock::stamp(std::uint64_t frame_ns, std::uint64_t now_ns) noexcept {
  std::uint64_t s = base_ns_ + frame_ns;
  if (now_ns > s + max_lag_ns_) {
    base_ns_ += now_ns - s;
    s = now_ns;
    ++rebases_;
  }
  return s;
}

}  // namespace tweezers::sim
