#pragma once
// Camera timestamps -> host CLOCK_MONOTONIC (docs/design/camera-clock.md). Each frame
// gives a pair (camera stamp, host stamp of its arrival); the host stamp is the
// camera stamp plus the offset plus a one-sided delay (readout, transfer, scheduling),
// so the smallest host - camera difference over a window is the offset plus the
// smallest delay. The first window measures the offset at start; later windows track
// it, and two successive window minima give the drift between the two clocks.
#include <cstdint>

namespace tweezers::frame_grabber {

class CameraClock {
 public:
  explicit CameraClock(std::uint64_t window_ns = 1'000'000'000ULL) noexcept : window_(window_ns) {}

  void observe(std::uint64_t camera_ns, std::uint64_t host_ns) noexcept;
  // Host time of a camera stamp; 0 before the first observation. The caller keeps it
  // no later than the frame's arrival (the camera stamps before it sends).
  std::uint64_t to_host(std::uint64_t camera_ns) const noexcept;
  bool ready() const noexcept { return have_; }
  std::int64_t offset_ns() const noexcept { return offset_; }  // host - camera, at ref_host_
  double drift_ppm() const noexcept { return drift_ * 1e6; }
  // A new connection (another camera clock, or a reset one): measure again.
  void reset() noexcept { *this = CameraClock(window_); }

 private:
  static constexpr double kMaxDrift = 200e-6;  // crystals: +-100 ppm; beyond is a step
  std::uint64_t window_;
  bool have_ = false;
  bool have_window_ = false;  // a whole window is behind us: drift can be estimated
  std::int64_t offset_ = 0;   // estimate at ref_host_
  std::uint64_t ref_host_ = 0;
  double drift_ = 0.0;  // d(offset)/d(host time)
  std::uint64_t window_start_ = 0;
  std::int64_t window_min_ = 0;
  std::uint64_t window_min_host_ = 0;
};

}  // namespace tweezers::frame_grabber
