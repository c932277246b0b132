// The feature track's estimator on synthetic measurements: its lag and noise on ramps
// and parabolas, its step response (inside and beyond the gate), its velocity from the
// second measurement, and when it restarts. The figures it prints are the README's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "services/tracker/track.hpp"
#include "services/tracker/tracker.hpp"

namespace tweezers::tracker {
namespace {

constexpr std::uint64_t kPeriodNs = 1'000'000;  // 1 kHz
constexpr double kDt = 1e-3;

struct Response {
  double mean = 0, rms = 0, max = 0;  // of the published error, px
  int rejected = 0;
  std::uint64_t restarts = 0;
};

// x(k) measured with Gaussian noise sd for n frames; errors of the published position
// counted from frame `from`.
template <class Truth>
Response run(double jerk, double min_sd, double sd, Truth truth, int n, int from,
             std::uint64_t seed = 3) {
  const FilterConfig config;
  FeatureTrack track(config, jerk, min_sd);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::normal_distribution<double> noise(0.0, sd);
  Response r;
  double sum = 0, sq = 0;
  int count = 0;
  for (int k = 0; k < n; ++k) {
    const std::uint64_t stamp = static_cast<std::uint64_t>(k + 1) * kPeriodNs;
    const double x = truth(k);
    const bool ok = track.measured(stamp, x + noise(rng), 100.0 + noise(rng), sd);
    if (!ok) ++r.rejected;
    FeatureEstimate e;
    track.publish(stamp, 0.0, e);
    if (k < from) continue;
    const double err = e.u - x;
    sum += err;
    sq += err * err;
    r.max = std::max(r.max, std::abs(err));
    ++count;
  }
  r.mean = sum / count;
  r.rms = std::sqrt(sq / count);
  r.restarts = track.restarts();
  return r;
}

const FilterConfig kDefaults;

TEST(TrackerFilter, NoLagOnRampsAndParabolasAndLessNoiseThanTheMeasurements) {
  std::printf("feature  input    motion                       mean lag  rms      noise ratio\n");
  for (const bool tip : {false, true}) {
    const double jerk = tip ? kDefaults.tip_jerk_px_s3 : kDefaults.target_jerk_px_s3;
    const double sd = tip ? 0.15 : 0.04;
    const double floor = tip ? kDefaults.tip_min_sd_px : kDefaults.target_min_sd_px;
    for (const double speed : {0.0, 10.0, 15.0}) {
      for (const double accel : {0.0, 0.1}) {
        const auto r = run(
            jerk, floor, sd, [&](int k) { return speed * k + 0.5 * accel * k * k; }, 400, 50);
        std::printf("%-8s %.3f px %4.0f px/frame %.1f px/frame^2    %+.4f  %.4f   %.2f\n",
                    tip ? "tip" : "target", sd, speed, accel, r.mean, r.rms, r.rms / sd);
        EXPECT_LT(std::abs(r.mean), 0.2 * sd) << speed << " " << accel;
        EXPECT_LT(r.rms, sd) << speed << " " << accel;
        EXPECT_EQ(r.restarts, 0U);
        EXPECT_LE(r.rejected, 1);
      }
    }
  }
}

TEST(TrackerFilter, StepResponse) {
  // A step of a few sigmas is followed within a few frames; one the gate refuses is a
  // jump: one frame refused, then the track restarts there.
  std::printf("feature  step px  frames to 10%%  overshoot px  rejected  restarts\n");
  for (const bool tip : {false, true}) {
    const double jerk = tip ? kDefaults.tip_jerk_px_s3 : kDefaults.target_jerk_px_s3;
    const double floor = tip ? kDefaults.tip_min_sd_px : kDefaults.target_min_sd_px;
    for (const double step : {tip ? 0.4 : 0.1, tip ? 1.0 : 0.3, 5.0}) {
      FeatureTrack track(kDefaults, jerk, floor);
      int settle = -1, rejected = 0;
      double overshoot = 0;
      for (int k = 0; k < 200; ++k) {
        const std::uint64_t stamp = static_cast<std::uint64_t>(k + 1) * kPeriodNs;
        const double x = k >= 100 ? step : 0.0;
        if (!track.measured(stamp, x, 0.0, floor)) ++rejected;
        FeatureEstimate e;
        track.publish(stamp, 0.0, e);
        if (k < 100) continue;
        overshoot = std::max(overshoot, e.u - step);
        if (settle < 0 && std::abs(e.u - step) <= 0.1 * step) settle = k - 100;
        if (settle >= 0 && std::abs(e.u - step) > 0.1 * step) settle = -1;
      }
      std::printf("%-8s %6.2f   %5d          %.4f        %d         %llu\n", tip ? "tip" : "target",
                  step, settle, overshoot, rejected,
                  static_cast<unsigned long long>(track.restarts()));
      ASSERT_GE(settle, 0) << step;
      EXPECT_LE(settle, 25) << step;
      if (step > 1.0 && !tip) {
        EXPECT_EQ(rejected, 1) << step;
        EXPECT_EQ(track.restarts(), 1U) << step;
      } else if (step > 1.0) {
        // The tip's larger process noise widens its gate to ~5 px after a refused frame:
        // the step is fused there, overshoots, is refused once more and restarts.
        EXPECT_LE(rejected, 2) << step;
        EXPECT_EQ(track.restarts(), 1U) << step;
      } else {
        EXPECT_EQ(track.restarts(), 0U) << step;
      }
    }
  }
}

TEST(TrackerFilter, TheVelocityComesFromTheFirstTwoMeasurements) {
  FeatureTrack track(kDefaults, kDefaults.target_jerk_px_s3, kDefaults.target_min_sd_px);
  FeatureEstimate e;
  ASSERT_TRUE(track.measured(kPeriodNs, 500.0, 300.0, 0.02));
  track.publish(kPeriodNs, 0.0, e);
  EXPECT_EQ(e.du, 0.0);                                            // unknown yet
  ASSERT_TRUE(track.measured(2 * kPeriodNs, 512.0, 295.0, 0.02));  // 12 and -5 px/frame
  track.publish(2 * kPeriodNs, 0.0, e);
  EXPECT_NEAR(e.du, 12.0 / kDt, 60.0);  // 0.5 %: the acceleration is still unknown
  EXPECT_NEAR(e.dv, -5.0 / kDt, 60.0);
  EXPECT_NEAR(e.u, 512.0, 0.001);
  EXPECT_EQ(track.restarts(), 0U);
}

TEST(TrackerFilter, ALostTrackRestartsAndIsCountedAndCoastingIsNot) {
  FeatureTrack track(kDefaults, kDefaults.target_jerk_px_s3, kDefaults.target_min_sd_px);
  std::uint64_t k = 1;
  for (; k <= 10; ++k) ASSERT_TRUE(track.measured(k * kPeriodNs, 5.0 * k, 0.0, 0.02));
  // Missed for coast_frames: still the same track, gated on its prediction.
  for (int i = 0; i < kDefaults.coast_frames; ++i, ++k) track.missed();
  ASSERT_TRUE(track.started());
  EXPECT_TRUE(track.measured(k * kPeriodNs, 5.0 * k, 0.0, 0.02));
  EXPECT_EQ(track.restarts(), 0U);
  ++k;
  // Missed for longer: lost; the next measurement starts a new track (counted).
  for (int i = 0; i <= kDefaults.coast_frames; ++i, ++k) track.missed();
  EXPECT_FALSE(track.started());
  EXPECT_TRUE(track.measured(k * kPeriodNs, 900.0, 0.0, 0.02));
  EXPECT_EQ(track.restarts(), 1U);
  track.reset();
  EXPECT_EQ(track.restarts(), 0U);
}

TEST(TrackerFilter, AnOutlierIsRefusedWithoutARestart) {
  FeatureTrack track(kDefaults, kDefaults.target_jerk_px_s3, kDefaults.target_min_sd_px);
  std::uint64_t k = 1;
  for (; k <= 20; ++k) ASSERT_TRUE(track.measured(k * kPeriodNs, 3.0 * k, 0.0, 0.02));
  EXPECT_FALSE(track.measured(k * kPeriodNs, 3.0 * k + 4.0, 0.0, 0.02));  // a speck, say
  ++k;
  EXPECT_TRUE(track.measured(k * kPeriodNs, 3.0 * k, 0.0, 0.02));
  FeatureEstimate e;
  track.publish(k * kPeriodNs, 0.0, e);
  EXPECT_NEAR(e.u, 3.0 * k, 0.05);
  EXPECT_NEAR(e.du, 3000.0, 50.0);
  EXPECT_EQ(track.restarts(), 0U);
}

}  // namespace
}  // namespace tweezers::tracker
