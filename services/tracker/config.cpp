#include "services/tracker/config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tweezers::tracker {
namespace {

using common::Bounds;
using common::ConfigMap;

int read_int(const ConfigMap& m, const std::string& key, int fallback, double min, double max) {
  return static_cast<int>(m.integer_or(key, fallback, Bounds{.min = min, .max = max}));
}

double read_positive(const ConfigMap& m, const std::string& key, double fallback) {
  return m.number_or(key, fallback, Bounds{.min = 0.0, .min_exclusive = true});
}

void read_acquisition(const ConfigMap& m, AcquisitionConfig& c) {
  c.subsample = read_int(m, "subsample", c.subsample, 1, 64);
  c.bright_delta = m.number_or("bright_delta", c.bright_delta, Bounds{.min = 1.0, .max = 254.0});
  c.dark_delta = m.number_or("dark_delta", c.dark_delta, Bounds{.min = 1.0, .max = 254.0});
  c.min_target_samples = read_int(m, "min_target_samples", c.min_target_samples, 1, 1e6);
  c.min_tip_samples = read_int(m, "min_tip_samples", c.min_tip_samples, 1, 1e6);
}

void read_target(const ConfigMap& m, TargetConfig& c) {
  c.min_radius_px = read_positive(m, "min_radius_px", c.min_radius_px);
  c.max_radius_px = read_positive(m, "max_radius_px", c.max_radius_px);
  if (c.max_radius_px <= c.min_radius_px)
    m.fail("max_radius_px", "must be larger than min_radius_px");
  c.rays = read_int(m, "rays", c.rays, 8, 360);
  c.search_px = m.number_or("search_px", c.search_px, Bounds{.min = 2.0, .max = 100.0});
  c.min_inlier_fraction =
      m.number_or("min_inlier_fraction", c.min_inlier_fraction, Bounds{.min = 0.1, .max = 1.0});
  c.min_quality = m.number_or("min_quality", c.min_quality, Bounds{.min = 0.0, .max = 1.0});
}

void read_tip(const ConfigMap& m, TipConfig& c) {
  const std::string from = m.choice_or("from", "auto", {"auto", "left", "right", "top", "bottom"});
  c.from = from == "auto"    ? Side::kAuto
           : from == "left"  ? Side::kLeft
           : from == "right" ? Side::kRight
           : from == "top"   ? Side::kTop
                             : Side::kBottom;
  c.sections = read_int(m, "sections", c.sections, 3, 64);
  c.section_start_px =
      m.number_or("section_start_px", c.section_start_px, Bounds{.min = 0.5, .max = 100.0});
  c.section_spacing_px =
      m.number_or("section_spacing_px", c.section_spacing_px, Bounds{.min = 0.5, .max = 50.0});
  c.half_width_px = m.number_or("half_width_px", c.half_width_px, Bounds{.min = 3.0, .max = 200.0});
  c.search_px = m.number_or("search_px", c.search_px, Bounds{.min = 2.0, .max = 100.0});
  c.shaft_width_px =
      m.number_or("shaft_width_px", c.shaft_width_px, Bounds{.min = 2.0, .max = 400.0});
  c.min_quality = m.number_or("min_quality", c.min_quality, Bounds{.min = 0.0, .max = 1.0});
  if (auto marker = m.map_if("marker")) {
    c.marker = marker->boolean("enabled");
    c.marker_min_radius_px =
        marker->number_or("min_radius_px", c.marker_min_radius_px, Bounds{.min = 1.0, .max = 50.0});
    c.marker_max_radius_px =
        marker->number_or("max_radius_px", c.marker_max_radius_px, Bounds{.min = 1.0, .max = 50.0});
    if (c.marker_max_radius_px <= c.marker_min_radius_px)
      marker->fail("max_radius_px", "must be larger than min_radius_px");
  }
}

void read_filter(const ConfigMap& m, FilterConfig& c) {
  c.predict_s = m.number_or("predict_s", c.predict_s, Bounds{.min = 0.0, .max = 0.1});
  c.nominal_dt_s = m.number_or("nominal_dt_s", c.nominal_dt_s,
                               Bounds{.min = 0.0, .max = 1.0, .min_exclusive = true});
  c.target_jerk_px_s3 = read_positive(m, "target_jerk_px_s3", c.target_jerk_px_s3);
  c.tip_jerk_px_s3 = read_positive(m, "tip_jerk_px_s3", c.tip_jerk_px_s3);
  c.max_speed_px_s = read_positive(m, "max_speed_px_s", c.max_speed_px_s);
  c.max_accel_px_s2 = read_positive(m, "max_accel_px_s2", c.max_accel_px_s2);
  // Below ~6 (95 %) the gate rejects good measurements every few dozen frames.
  c.gate_nis = m.number_or("gate_nis", c.gate_nis, Bounds{.min = 6.0, .max = 1e6});
  c.jump_frames = read_int(m, "jump_frames", c.jump_frames, 1, 100);
  c.coast_frames = read_int(m, "coast_frames", c.coast_frames, 0, 1000);
  c.target_min_sd_px = read_positive(m, "target_min_sd_px", c.target_min_sd_px);
  c.tip_min_sd_px = read_positive(m, "tip_min_sd_px", c.tip_min_sd_px);
}

}  // namespace

int scan_step_for(double min_radius_px, double shaft_width_px) noexcept {
  const double step =
      std::floor(std::min(min_radius_px * std::numbers::sqrt2, 0.5 * shaft_width_px));
  return step < 1.0 ? 1 : step > 64.0 ? 64 : static_cast<int>(step);
}

TrackerConfig parse_tracker_config(const ConfigMap& root) {
  TrackerConfig c;
  c.max_width = read_int(root, "max_width", c.max_width, 16, 1280);
  c.max_height = read_int(root, "max_height", c.max_height, 16, 1024);
  c.lost_after = read_int(root, "lost_after", c.lost_after, 1, 1000);
  auto acquisition = root.map_if("acquisition");
  if (acquisition) read_acquisition(*acquisition, c.acquisition);
  if (auto m = root.map_if("target")) read_target(*m, c.target);
  if (auto m = root.map_if("tip")) read_tip(*m, c.tip);
  if (!acquisition || !acquisition->has("subsample"))
    c.acquisition.subsample = scan_step_for(c.target.min_radius_px, c.tip.shaft_width_px);
  if (auto m = root.map_if("filter")) read_filter(*m, c.filter);
  if (static_cast<double>(c.acquisition.subsample) > c.target.min_radius_px * 1.5)
    root.fail("acquisition",
              "subsample must not exceed 1.5 * target.min_radius_px, or small "
              "targets fall between the scanned pixels");
  root.finish();
  return c;
}

TrackerConfig load_tracker_config(const std::string& path) {
  return parse_tracker_config(common::ConfigMap::load_file(path));
}

}  // namespace tweezers::tracker
