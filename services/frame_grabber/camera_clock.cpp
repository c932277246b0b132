#include "services/frame_grabber/camera_clock.hpp"

#include <algorithm>

namespace tweezers::frame_grabber {

void CameraClock::observe(std::uint64_t camera_ns, std::uint64_t host_ns) noexcept {
  const auto d = static_cast<std::int64_t>(host_ns - camera_ns);
  if (!have_) {
    have_ = true;
    offset_ = d;
    ref_host_ = host_ns;
    window_start_ = host_ns;
    window_min_ = d;
    window_min_host_ = host_ns;
    return;
  }
  if (d < window_min_) {
    window_min_ = d;
    window_min_host_ = host_ns;
  }
  // Until the first window closes, the running minimum is the best estimate there is.
  if (!have_window_ && d < offset_) {
    offset_ = d;
    ref_host_ = host_ns;
  }
  // Signed: a frame with a shorter delay may arrive stamped before the one before it.
  if (static_cast<std::int64_t>(host_ns - window_start_) < static_cast<std::int64_t>(window_))
    return;
  // Minima closer than half a window apart say more about the delay's noise than drift.
  if (have_window_ && window_min_host_ > ref_host_ + window_ / 2) {
    const double dt = static_cast<double>(window_min_host_ - ref_host_);
    const double measured = static_cast<double>(window_min_ - offset_) / dt;
    // Averaged over windows: a loaded host moves the delay floor, not the crystal.
    drift_ = std::clamp(0.5 * drift_ + 0.5 * measured, -kMaxDrift, kMaxDrift);
  }
  have_window_ = true;
  offset_ = window_min_;
  ref_host_ = window_min_host_;
  window_start_ = host_ns;
  window_min_ = d;
  window_min_host_ = host_ns;
}

std::uint64_t CameraClock::to_host(std::uint64_t camera_ns) const noexcept {
  if (!have_) return 0;
  // The camera stamp's host time, first without drift, then with it.
  const auto host0 = static_cast<std::int64_t>(camera_ns) + offset_;
  const double since = static_cast<double>(host0 - static_cast<std::int64_t>(ref_host_));
  return static_cast<std::uint64_t>(host0 + static_cast<std::int64_t>(drift_ * since));
}

}  // namespace tweezers::frame_grabber
