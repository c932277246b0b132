#pragma once
// The tracker's configuration, validated once (config/services/tracker.yaml). Defaults
// suit the simulator's frames: mid-grey background ~90, a bright disc of ~20-25 px
// radius, a dark (~25) tweezers silhouette entering from the left.
#include <string>

#include "common/config.hpp"

namespace tweezers::tracker {

// Which image border the tweezers enter from: the tip is the silhouette's extreme point
// along its long axis, on the side away from this border. kAuto: found in each
// acquisition from the image (the silhouette's end nearer a border is its base).
enum class Side { kAuto, kLeft, kRight, kTop, kBottom };

// The acquisition's default scan step: the largest that still puts a sample inside every
// target of min_radius_px (the largest circle between the points of a square grid has
// radius step / sqrt 2) and crosses the tweezers' shaft of shaft_width_px in consecutive
// scan rows (at most half its width), so the shaft is one blob. Larger features, faster
// scan.
int scan_step_for(double min_radius_px, double shaft_width_px) noexcept;

struct AcquisitionConfig {
  // Scan every n-th pixel of every n-th row; when not configured,
  // scan_step_for(target.min_radius_px, tip.shaft_width_px) (8 for the defaults).
  int subsample = 8;
  double bright_delta = 40.0;  // grey levels above the background for the target
  double dark_delta = 30.0;    // grey levels below the background for the tweezers
  int min_target_samples = 2;  // subsampled pixels a target candidate needs
  int min_tip_samples = 8;     // subsampled pixels a silhouette candidate needs
};

struct TargetConfig {
  double min_radius_px = 6.0;
  double max_radius_px = 60.0;
  int rays = 32;           // radial edge searches for the circle fit
  double search_px = 8.0;  // edge search half-range around the predicted radius
  double min_inlier_fraction = 0.5;
  double min_quality = 0.3;  // below this the target counts as lost
};

struct TipConfig {
  Side from = Side::kAuto;
  int sections = 10;              // cross-sections behind the tip that give the axis
  double section_start_px = 3.0;  // first cross-section's distance behind the tip
  double section_spacing_px = 2.0;
  double half_width_px = 16.0;   // cross-section search half-length
  double search_px = 24.0;       // axial search beyond the predicted tip
  double shaft_width_px = 24.0;  // the silhouette's width away from its point (scan step)
  double min_quality = 0.3;
  // A bright round marker at the tip: when enabled the tip is the marker's centre, found
  // near the silhouette's extreme, instead of the extreme itself.
  bool marker = false;
  double marker_min_radius_px = 2.0;
  double marker_max_radius_px = 8.0;
};

// The constant-acceleration Kalman filter of each feature (filter.hpp, track.hpp).
struct FilterConfig {
  double predict_s = 0.0;       // reported positions are predicted this far ahead (latency)
  double nominal_dt_s = 0.001;  // used when stamps do not advance (offline sequences)
  // Process noise: the rms jerk each feature's motion is expected to have [px/s^3]. Larger
  // follows changes of acceleration faster, smaller smooths more (services/tracker/README.md).
  double target_jerk_px_s3 = 2.0e7;
  double tip_jerk_px_s3 = 1.0e8;
  // A new track's velocity and acceleration are unknown up to these (the gate of its
  // second frame).
  double max_speed_px_s = 25000.0;
  double max_accel_px_s2 = 2.0e6;
  // Innovations with a larger NIS (chi-square, 2 degrees of freedom) are not fused. Ten
  // sigma: a tighter gate (16, four sigma) refused the grain's real changes of motion at
  // the tweezers' contact in the sim, and the downward case fell from 99 % to 75 %.
  double gate_nis = 100.0;
  int jump_frames = 2;   // consecutive rejected measurements that restart the track there
  int coast_frames = 3;  // frames without a measurement after which the track is lost
  // Floors of a measurement's standard deviation per axis: the fits' residuals miss the
  // errors that vary with the sub-pixel phase (~0.03 px for the disc, ~0.1 px for the tip),
  // and a filter told less rejects good measurements in a track's first frames.
  double target_min_sd_px = 0.04;
  double tip_min_sd_px = 0.12;
};

struct TrackerConfig {
  int max_width = 1280;  // workspace is sized for frames up to this size
  int max_height = 1024;
  int lost_after = 1;  // frames a feature may fail in its ROI before re-acquiring
  AcquisitionConfig acquisition;
  TargetConfig target;
  TipConfig tip;
  FilterConfig filter;
};

// Reads and validates; throws common::ConfigError naming file, line and key. Keys left
// out keep the defaults above; unknown keys are refused.
TrackerConfig parse_tracker_config(const common::ConfigMap& root);
TrackerConfig load_tracker_config(const std::string& path);

}  // namespace tweezers::tracker
