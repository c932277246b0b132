#include <gtest/gtest.h>

#include <string>

#include "services/tracker/config.hpp"

namespace tweezers::tracker {
namespace {

TrackerConfig parse(const std::string& text) {
  return parse_tracker_config(common::ConfigMap::load_string(text, "tracker.yaml"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TrackerConfig, TheShippedFileParsesToTheDefaults) {
  const std::string dir =
      std::getenv("TWEEZERS_SOURCE_DIR") ? std::getenv("TWEEZERS_SOURCE_DIR") : ".";
  const TrackerConfig c = load_tracker_config(dir + "/config/services/tracker.yaml");
  const TrackerConfig d;
  EXPECT_EQ(c.acquisition.subsample, d.acquisition.subsample);
  EXPECT_EQ(c.target.rays, d.target.rays);
  EXPECT_EQ(c.tip.from, Side::kAuto);
  EXPECT_DOUBLE_EQ(c.filter.target_jerk_px_s3, d.filter.target_jerk_px_s3);
  EXPECT_DOUBLE_EQ(c.filter.tip_jerk_px_s3, d.filter.tip_jerk_px_s3);
  EXPECT_DOUBLE_EQ(c.filter.max_speed_px_s, d.filter.max_speed_px_s);
  EXPECT_DOUBLE_EQ(c.filter.max_accel_px_s2, d.filter.max_accel_px_s2);
  EXPECT_DOUBLE_EQ(c.filter.gate_nis, d.filter.gate_nis);
  EXPECT_EQ(c.filter.jump_frames, d.filter.jump_frames);
  EXPECT_EQ(c.filter.coast_frames, d.filter.coast_frames);
  EXPECT_DOUBLE_EQ(c.filter.target_min_sd_px, d.filter.target_min_sd_px);
  EXPECT_DOUBLE_EQ(c.filter.tip_min_sd_px, d.filter.tip_min_sd_px);
  EXPECT_DOUBLE_EQ(c.tip.search_px, d.tip.search_px);
}

TEST(TrackerConfig, ReadsValues) {
  const TrackerConfig c = parse("lost_after: 3\ntip: {from: right}\nfilter: {predict_s: 0.002}\n");
  EXPECT_EQ(c.lost_after, 3);
  EXPECT_EQ(c.tip.from, Side::kRight);
  EXPECT_EQ(parse("tip: {from: auto}\n").tip.from, Side::kAuto);
  EXPECT_DOUBLE_EQ(c.filter.predict_s, 0.002);
  EXPECT_FALSE(c.tip.marker);
  EXPECT_TRUE(parse("tip: {marker: {enabled: true}}\n").tip.marker);
}

TEST(TrackerConfig, TheScanStepFollowsTheSmallestTargetUnlessSet) {
  EXPECT_EQ(scan_step_for(6.0, 24.0), 8);                                       // 6 * sqrt 2 = 8.49
  EXPECT_EQ(parse("target: {min_radius_px: 14}\n").acquisition.subsample, 12);  // shaft 24 / 2
  EXPECT_EQ(parse("target: {min_radius_px: 14}\ntip: {shaft_width_px: 60}\n").acquisition.subsample,
            19);
  EXPECT_EQ(parse("target: {min_radius_px: 2}\n").acquisition.subsample, 2);
  EXPECT_EQ(parse("acquisition: {bright_delta: 50}\n").acquisition.subsample, 8);
  EXPECT_EQ(
      parse("acquisition: {subsample: 4}\ntarget: {min_radius_px: 14}\n").acquisition.subsample, 4);
}

TEST(TrackerConfig, RefusesUnknownKeysWithFileLineAndKey) {
  const std::string e = error_of("target:\n  rays: 48\n  raus: 3\n");
  EXPECT_NE(e.find("tracker.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("raus"), std::string::npos) << e;
}

TEST(TrackerConfig, RefusesBadValues) {
  EXPECT_NE(error_of("target: {min_radius_px: 30, max_radius_px: 20}\n").find("max_radius_px"),
            std::string::npos);
  EXPECT_NE(error_of("filter: {gate_nis: 2}\n").find("gate_nis"), std::string::npos);
  EXPECT_NE(error_of("filter: {alpha: 0.6}\n").find("alpha"),
            std::string::npos);  // no longer a key
  EXPECT_NE(error_of("filter: {tip_jerk_px_s3: 0}\n").find("tip_jerk_px_s3"), std::string::npos);
  EXPECT_NE(error_of("tip: {from: above}\n").find("from"), std::string::npos);
  EXPECT_NE(error_of("acquisition: {subsample: 0}\n").find("subsample"), std::string::npos);
  EXPECT_NE(error_of("acquisition: {subsample: 12}\n").find("min_radius_px"), std::string::npos);
  EXPECT_NE(error_of("max_width: 4000\n").find("max_width"), std::string::npos);
  EXPECT_NE(error_of("tip: {marker: {enabled: true, min_radius_px: 5, max_radius_px: 3}}\n")
                .find("max_radius_px"),
            std::string::npos);
  EXPECT_NE(error_of("tip: {marker: {min_radius_px: 5}}\n").find("enabled"), std::string::npos);
}

}  // namespace
}  // namespace tweezers::tracker
