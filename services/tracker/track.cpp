#include "services/tracker/track.hpp"

#include <algorithm>
#include <cmath>

#include "services/tracker/tracker.hpp"

namespace tweezers::tracker {

FeatureTrack::FeatureTrack(const FilterConfig& config, double jerk_px_s3, double min_sd_px) noexcept
    : c_(config), min_sd_(min_sd_px), filter_(config, jerk_px_s3) {}

void FeatureTrack::reset() noexcept {
  filter_.reset();
  ever_started_ = false;
  rejected_ = 0;
  coasted_ = 0;
  restarts_ = 0;
}

void FeatureTrack::restart(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept {
  // The previous rejected measurement, if it is recent and a plausible step from this
  // one, gives the new track its velocity at once.
  const double dt =
      stamp_ns > rejected_ns_ ? static_cast<double>(stamp_ns - rejected_ns_) * 1e-9 : 0.0;
  const bool pair = rejected_ > 0 && dt > 0.0 && dt <= 3.0 * c_.nominal_dt_s &&
                    std::hypot(mx - rejected_x_, my - rejected_y_) <= c_.max_speed_px_s * dt;
  if (pair) {
    filter_.start_from_two(rejected_ns_, rejected_x_, rejected_y_, stamp_ns, mx, my, sd);
  } else {
    filter_.start(stamp_ns, mx, my, sd);
  }
  if (ever_started_) ++restarts_;
  ever_started_ = true;
  rejected_ = 0;
  coasted_ = 0;
}

bool FeatureTrack::measured(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept {
  sd = std::max(sd, min_sd_);
  if (!std::isfinite(mx) || !std::isfinite(my) || !std::isfinite(sd)) {
    missed();
    return false;
  }
  if (!filter_.started()) {
    restart(stamp_ns, mx, my, sd);
    return true;
  }
  if (filter_.nis(stamp_ns, mx, my, sd) <= c_.gate_nis) {
    filter_.update(stamp_ns, mx, my, sd);
    rejected_ = 0;
    coasted_ = 0;
    return true;
  }
  if (rejected_ + 1 >= c_.jump_frames) {
    restart(stamp_ns, mx, my, sd);
    return true;
  }
  ++rejected_;
  rejected_x_ = mx;
  rejected_y_ = my;
  rejected_ns_ = stamp_ns;
  if (++coasted_ > c_.coast_frames) filter_.reset();
  return false;
}

void FeatureTrack::missed() noexcept {
  if (++coasted_ > c_.coast_frames) {
    filter_.reset();
    rejected_ = 0;
  }
}

void FeatureTrack::publish(std::uint64_t stamp_ns, double offset_s,
                           FeatureEstimate& e) const noexcept {
  if (!filter_.started()) return;
  const std::uint64_t last = filter_.stamp_ns();
  const double since = stamp_ns >= last ? static_cast<double>(stamp_ns - last) * 1e-9
                                        : -static_cast<double>(last - stamp_ns) * 1e-9;
  filter_.ahead(since + offset_s, e.u, e.v, e.du, e.dv, e.sd_px);
}

}  // namespace tweezers::tracker
