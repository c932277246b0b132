#include "services/tracker/tracker.hpp"

#include <algorithm>
#include <cmath>

#include "common/clock.hpp"
#include "services/tracker/marker.hpp"

namespace tweezers::tracker {

const char* to_string(StepStatus s) noexcept {
  switch (s) {
    case StepStatus::kOk:
      return "ok";
    case StepStatus::kEmptyImage:
      return "empty image";
    case StepStatus::kTooLarge:
      return "image larger than the configured max_width/max_height";
  }
  return "unknown";
}

namespace {
// The marker is measured like the target, with its own radius range.
TargetConfig marker_config(const TrackerConfig& c) {
  TargetConfig m;
  m.min_radius_px = c.tip.marker_min_radius_px;
  m.max_radius_px = c.tip.marker_max_radius_px;
  m.rays = 24;
  m.search_px = 3.0;
  m.min_inlier_fraction = 0.5;
  m.min_quality = c.tip.min_quality;
  return m;
}
}  // namespace

Tracker::Tracker(const TrackerConfig& config)
    : config_(config),
      acquirer_(config.acquisition, config.target, config.tip, config.max_width, config.max_height),
      target_refiner_(config.target, config.acquisition.bright_delta),
      tip_refiner_(config.tip, config.acquisition.dark_delta),
      marker_refiner_(marker_config(config), config.acquisition.bright_delta),
      target_filter_(config.filter, config.filter.target_jerk_px_s3,
                     config.filter.target_min_sd_px),
      tip_filter_(config.filter, config.filter.tip_jerk_px_s3, config.filter.tip_min_sd_px) {}

void Tracker::reset() noexcept {
  target_track_ = Track{};
  tip_track_ = Track{};
  target_filter_.reset();
  tip_filter_.reset();
  tip_refiner_.forget();
  // Everything a past frame left behind, so the next frames alone decide what comes out.
  acq_ = AcquisitionResult{};
  target_m_ = TargetMeasurement{};
  tip_m_ = TipMeasurement{};
  background_ = 0.0;
  dark_ = 0.0;
  radius_ = 0.0;
  marker_radius_ = 0.0;
  axis_x_ = 1.0;
  axis_y_ = 0.0;
}

double Tracker::target_reach(double radius) const noexcept {
  // The rays' far end (target.cpp: search range plus the outside levels' 3 px).
  return std::clamp(radius, config_.target.min_radius_px, config_.target.max_radius_px) +
         config_.target.search_px + 4.0;
}

double Tracker::tip_reach() const noexcept {
  // The cross-sections behind the tip and the axial search beyond it (tip.cpp).
  const TipConfig& t = config_.tip;
  const double behind = t.section_start_px + t.sections * t.section_spacing_px;
  const double half = t.marker ? t.search_px + t.marker_max_radius_px : t.half_width_px;
  return std::max(behind, t.search_px) + half;
}

void Tracker::miss(Track& t) noexcept {
  if (++t.misses >= config_.lost_after) t.tracking = false;
}

void Tracker::measure_target(const ImageView& img, double x, double y, double r,
                             bool predicted) noexcept {
  target_refiner_.measure(img, x, y, r, background_, predicted, target_m_);
}

void Tracker::measure_tip(const ImageView& img, double x, double y, double ax, double ay,
                          bool predicted) noexcept {
  if (!config_.tip.marker) {
    tip_refiner_.measure(img, x, y, ax, ay, background_, dark_, predicted, tip_m_);
    return;
  }
  // Marker mode: (x, y) is the silhouette's extreme (acquisition) or the marker's
  // predicted centre (tracking).
  double mx = x, my = y, mr = marker_radius_;
  if (!predicted) {
    const Spot spot = find_bright_spot(
        img, x, y, static_cast<int>(config_.tip.search_px + config_.tip.marker_max_radius_px),
        background_ + 0.5 * config_.acquisition.bright_delta);
    if (!spot.found) return;
    mx = spot.x;
    my = spot.y;
    mr = spot.radius;
  }
  TargetMeasurement m;
  marker_refiner_.measure(img, mx, my, mr, background_, predicted, m);
  if (!m.valid) return;
  marker_radius_ = m.radius;
  tip_m_.valid = true;
  tip_m_.x = m.x;
  tip_m_.y = m.y;
  tip_m_.axis_x = ax;
  tip_m_.axis_y = ay;
  tip_m_.width = 2.0 * m.radius;
  tip_m_.quality = m.quality;
  tip_m_.sd = m.inliers > 0 ? m.rms * std::sqrt(2.0 / m.inliers) : 1e9;
}

namespace {
// A prediction whose standard deviation exceeds this fraction of its ROI's reach is not
// searched around: the feature may be anywhere in it (a track's second frame, before its
// velocity is known), so acquisition finds it instead.
constexpr double kTargetRoiSigmas = 4.0;  // the fine round searches +-2 px around it
constexpr double kTargetFineRange = 2.0;
constexpr double kTipRoiSigmas = 4.0;
// A tracked target measured this far from where its rays started is measured again from
// the fitted centre: the rays were not radial and their half-way levels lean.
constexpr double kRemeasurePx = 0.75;

double target_sd(const TargetMeasurement& m) noexcept {
  // A circle fit's centre from n edge points of radial scatter rms: sqrt(2 / n) rms per axis.
  return m.inliers > 0 ? m.rms * std::sqrt(2.0 / m.inliers) : 1e9;
}
}  // namespace

void Tracker::track_target(const ImageView& img, std::uint64_t stamp_ns) noexcept {
  if (!target_track_.tracking) return;
  double u = 0, v = 0, sd = 0;
  target_filter_.predict(stamp_ns, u, v, sd);
  double vx = 0, vy = 0;
  target_filter_.predict_velocity(stamp_ns, vx, vy);
  target_refiner_.set_blur(vx * exposure_s_, vy * exposure_s_);
  const double ox = img.origin_x, oy = img.origin_y;
  if (kTargetRoiSigmas * sd > kTargetFineRange) {
    // Too uncertain for one fine round: chords from the prediction, as in acquisition.
    measure_target(img, u - ox, v - oy, radius_, false);
  } else {
    measure_target(img, u - ox, v - oy, radius_, true);
    if (target_m_.valid &&
        std::hypot(target_m_.x - (u - ox), target_m_.y - (v - oy)) > kRemeasurePx)
      measure_target(img, target_m_.x, target_m_.y, target_m_.radius, true);
  }
  if (!target_m_.valid) miss(target_track_);
}

void Tracker::track_tip(const ImageView& img, std::uint64_t stamp_ns) noexcept {
  if (!tip_track_.tracking) return;
  double u = 0, v = 0, sd = 0;
  tip_filter_.predict(stamp_ns, u, v, sd);
  double vx = 0, vy = 0;
  tip_filter_.predict_velocity(stamp_ns, vx, vy);
  tip_refiner_.set_blur(vx * exposure_s_, vy * exposure_s_);
  if (kTipRoiSigmas * sd > config_.tip.section_start_px + config_.tip.search_px) {
    tip_track_.tracking = false;
    return;
  }
  measure_tip(img, u - img.origin_x, v - img.origin_y, axis_x_, axis_y_, true);
  if (!tip_m_.valid) miss(tip_track_);
}

void Tracker::acquire(const ImageView& img, TrackerOutput& out) noexcept {
  acquirer_.run(img, acq_);
  out.acquisition_ran = true;
  background_ = acq_.background;
  // The coarse positions are off by up to a scan step.
  const double slack = config_.acquisition.subsample;
  if (!target_track_.tracking && acq_.target.found)
    prefetch_box(img, acq_.target.x, acq_.target.y, target_reach(acq_.target.radius) + slack);
  if (!tip_track_.tracking && acq_.tweezers.found)
    prefetch_box(img, acq_.tweezers.tip_x, acq_.tweezers.tip_y, tip_reach() + slack);
  if (!target_track_.tracking && acq_.target.found) {
    measure_target(img, acq_.target.x, acq_.target.y, acq_.target.radius, false);
    if (target_m_.valid) {
      target_track_ = Track{.tracking = true, .misses = 0};
      out.target.acquired = true;
    }
  }
  if (!tip_track_.tracking && acq_.tweezers.found) {
    dark_ = acq_.tweezers.level;
    // A new track may be other tweezers, or the same seen otherwise: its taper is learnt
    // afresh (a track's second frame acquires too, so that frame keeps it).
    if (!tip_filter_.started()) tip_refiner_.forget();
    measure_tip(img, acq_.tweezers.tip_x, acq_.tweezers.tip_y, acq_.tweezers.axis_x,
                acq_.tweezers.axis_y, false);
    if (tip_m_.valid) {
      tip_track_ = Track{.tracking = true, .misses = 0};
      out.tip.acquired = true;
    }
  }
}

void Tracker::publish(std::uint64_t stamp_ns, double to_start_s, TrackerOutput& out) noexcept {
  const double ox = acq_ox_, oy = acq_oy_;
  if (target_m_.valid) {
    target_track_.misses = 0;
    radius_ = target_m_.radius;
    // Follow slow changes of the lighting around the target.
    background_ = 0.8 * background_ + 0.2 * target_m_.background;
    const double u = target_m_.x + ox;
    const double v = target_m_.y + oy;
    out.target.valid = target_filter_.measured(stamp_ns, u, v, target_sd(target_m_));
    out.target.quality = target_m_.quality;
    out.target.measured_u = u;
    out.target.measured_v = v;
    out.target_radius_px = target_m_.radius;
  } else {
    target_filter_.missed();
  }
  if (tip_m_.valid) {
    tip_track_.misses = 0;
    axis_x_ = tip_m_.axis_x;
    axis_y_ = tip_m_.axis_y;
    const double u = tip_m_.x + ox;
    const double v = tip_m_.y + oy;
    out.tip.valid = tip_filter_.measured(stamp_ns, u, v, tip_m_.sd);
    out.tip.quality = tip_m_.quality;
    out.tip.measured_u = u;
    out.tip.measured_v = v;
    out.tip_axis_u = axis_x_;
    out.tip_axis_v = axis_y_;
  } else {
    tip_filter_.missed();
  }
  // A measurement the gate refused is not trusted: the next frame looks for it afresh.
  if (target_m_.valid && !out.target.valid) miss(target_track_);
  if (tip_m_.valid && !out.tip.valid) miss(tip_track_);
  const double offset = to_start_s + config_.filter.predict_s;
  target_filter_.publish(stamp_ns, offset, out.target);
  tip_filter_.publish(stamp_ns, offset, out.tip);
  out.target_restarts = target_filter_.restarts();
  out.tip_restarts = tip_filter_.restarts();
}

StepStatus Tracker::step(const ImageView& img, std::uint64_t exposure_start_ns, TrackerOutput& out,
                         std::uint32_t exposure_us) noexcept {
  const std::uint64_t t0 = common::monotonic_ns();
  out = TrackerOutput{};
  // A blurred feature is measured where it was in the middle of the exposure: the filters
  // run on mid-exposure stamps, and the reported positions are moved back to the
  // exposure's start (the frame's stamp) before the latency prediction.
  const std::uint64_t stamp_ns = exposure_start_ns + static_cast<std::uint64_t>(exposure_us) * 500U;
  const double to_start_s = -0.5e-6 * exposure_us;
  if (img.data == nullptr || img.width < 2 || img.height < 2) return StepStatus::kEmptyImage;
  if (img.width > config_.max_width || img.height > config_.max_height)
    return StepStatus::kTooLarge;
  exposure_s_ = 1e-6 * exposure_us;
  target_refiner_.set_blur(0.0, 0.0);
  tip_refiner_.set_blur(0.0, 0.0);
  acq_ox_ = img.origin_x;
  acq_oy_ = img.origin_y;
  target_m_ = TargetMeasurement{};
  tip_m_ = TipMeasurement{};

  // Tracking: both regions asked for first, so their cache misses overlap.
  if (target_track_.tracking || tip_track_.tracking) {
    double u = 0, v = 0, sd = 0;
    if (target_track_.tracking) {
      target_filter_.predict(stamp_ns, u, v, sd);
      prefetch_box(img, u - acq_ox_, v - acq_oy_, target_reach(radius_));
    }
    if (tip_track_.tracking) {
      tip_filter_.predict(stamp_ns, u, v, sd);
      prefetch_box(img, u - acq_ox_, v - acq_oy_, tip_reach());
    }
  }
  track_target(img, stamp_ns);
  track_tip(img, stamp_ns);
  // Acquisition, in this same frame, for whichever feature is not tracked.
  if (!target_track_.tracking || !tip_track_.tracking) acquire(img, out);
  publish(stamp_ns, to_start_s, out);
  out.background = background_;
  out.processing_ns = common::monotonic_ns() - t0;
  return StepStatus::kOk;
}

}  // namespace tweezers::tracker
