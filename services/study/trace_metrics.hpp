#pragma once
// Metrics beyond success, from one trial's trace (tweezers-trials --trace: a CSV row per
// frame with the ground truth and the servo's state). A metric that does not apply to a
// trial (no touchdown in the air cases, no close when the grain was missed) is NaN.
#include <cmath>
#include <limits>
#include <string>

namespace tweezers::study {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TraceParams {
  double flip_speed_m_s = 0.3;  // the sim's world.flip_speed
  double grain_radius_m = 0.005;
  double after_touchdown_s = 0.03;
};

struct TrialMetrics {
  // The 30 ms after the tips first touch the table (plane case; Eq. 10's claim is a
  // smoother motion there), or, when they never do, after the descent ends (the first
  // frame within 0.5 mm of the lowest tip height): RMS image error |grain - tip| [px]
  // and RMS tip jerk [m/s^3].
  double touchdown_error_px = kNaN;
  double touchdown_jerk_m_s3 = kNaN;
  // Passive joint: times the tweezers start sliding in the grip, and times the grip
  // starts turning in the air (soft-finger -> point contact off the table).
  double slip_events = kNaN;
  double turn_events_air = kNaN;
  // Grain-to-tip speed when the servo starts closing, and on the frame before the
  // nearer arm reaches the grain; the flip margin is the sim's flip speed minus the latter (< 0:
  // flipped).
  double close_rel_speed_m_s = kNaN;
  double touch_rel_speed_m_s = kNaN;
  double flip_margin_m_s = kNaN;
};

// Throws std::runtime_error naming the file and line on a malformed trace.
TrialMetrics trace_metrics(const std::string& csv_path, const TraceParams& p);

}  // namespace tweezers::study
