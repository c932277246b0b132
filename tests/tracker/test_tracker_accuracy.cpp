// Sub-pixel accuracy on rendered frames with sensor noise: the tracker's targets are
// target < 0.1 px RMS and tip < 0.5 px RMS at noise sigma 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "services/tracker/tracker.hpp"
#include "tests/tracker/scene_helper.hpp"

namespace tweezers::tracker {
namespace {

using testing::render;
using testing::scene;
using testing::sensor;

struct Errors {
  double target_sq = 0, tip_sq = 0, target_max = 0, tip_max = 0;
  int n = 0, target_found = 0, tip_found = 0;
  double target_rms() const { return std::sqrt(target_sq / target_found); }
  double tip_rms() const { return std::sqrt(tip_sq / tip_found); }
};

double distance_to_segment(double u, double v, const sim_render::Tweezers& t) {
  const double ex = t.grip_u - t.tip_u, ey = t.grip_v - t.tip_v;
  const double s =
      std::clamp(((u - t.tip_u) * ex + (v - t.tip_v) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(u - t.tip_u - s * ex, v - t.tip_v - s * ey);
}

// Each frame is acquired from scratch (reset), so this measures single-frame accuracy,
// not the filter's smoothing.
Errors run(const sim_render::SensorConfig& sc, int frames, std::uint32_t seed,
           const std::function<void(sim_render::Scene&)>& tweak = {}) {
  sim_render::Renderer renderer(sc);
  Tracker tracker(TrackerConfig{});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(400, 1100), vy(200, 800), rr(18, 26), tipx(200, 700),
      tipy(300, 900), frac(0, 1);
  Errors e;
  for (int i = 0; i < frames; ++i) {
    auto s = scene(ux(rng), vy(rng), rr(rng), tipx(rng), tipy(rng), static_cast<std::uint64_t>(i));
    // Keep the tip well away from the disc here; overlap has its own test.
    if (std::hypot(s.disc.u - s.tweezers.tip_u, s.disc.v - s.tweezers.tip_v) < 80) {
      s.disc.u += 150;
    }
    s.tweezers.grip_v = s.tweezers.tip_v - 80.0 - 200.0 * frac(rng);
    // Nor behind the shaft (occlusion is tested in test_tracker_tracking).
    while (distance_to_segment(s.disc.u, s.disc.v, s.tweezers) < s.disc.radius + 20.0) {
      s.disc.v += 60.0;
    }
    if (tweak) tweak(s);
    const auto f = render(renderer, s);
    tracker.reset();
    TrackerOutput out;
    EXPECT_EQ(tracker.step(f.view(), 1000, out), StepStatus::kOk);
    ++e.n;
    if (out.target.valid) {
      // With motion blur the truth is the mid-exposure position.
      const double half = 0.5 * s.exposure_s;
      const double d = std::hypot(out.target.measured_u - (s.disc.u + s.disc.du * half),
                                  out.target.measured_v - (s.disc.v + s.disc.dv * half));
      e.target_sq += d * d;
      e.target_max = std::max(e.target_max, d);
      ++e.target_found;
    }
    if (out.tip.valid) {
      const double half = 0.5 * s.exposure_s;
      const double d =
          std::hypot(out.tip.measured_u - (s.tweezers.tip_u + s.tweezers.tip_du * half),
                     out.tip.measured_v - (s.tweezers.tip_v + s.tweezers.tip_dv * half));
      e.tip_sq += d * d;
      e.tip_max = std::max(e.tip_max, d);
      ++e.tip_found;
    }
  }
  std::printf("frames %d: target found %d rms %.4f max %.4f | tip found %d rms %.4f max %.4f\n",
              e.n, e.target_found, e.target_rms(), e.target_max, e.tip_found, e.tip_rms(),
              e.tip_max);
  return e;
}

TEST(TrackerAccuracy, NoiseFreeFramesAreMeasuredAlmostExactly) {
  const Errors e = run(sensor(0.0), 40, 1);
  EXPECT_EQ(e.target_found, e.n);
  EXPECT_EQ(e.tip_found, e.n);
  EXPECT_LT(e.target_rms(), 0.05);
  EXPECT_LT(e.tip_rms(), 0.3);
}

TEST(TrackerAccuracy, WithSensorNoiseSigma2MeetsTheIssuesFigures) {
  const Errors e = run(sensor(2.0), 60, 2);
  EXPECT_EQ(e.target_found, e.n);
  EXPECT_EQ(e.tip_found, e.n);
  EXPECT_LT(e.target_rms(), 0.1);
  EXPECT_LT(e.tip_rms(), 0.5);
}

TEST(TrackerAccuracy, OffAxisLightStillGivesTheSilhouettesCentre) {
  // The intensity centroid of such a ball leans toward the light; its outline does not.
  const Errors e = run(sensor(2.0), 60, 3, [](sim_render::Scene& s) {
    s.disc.light_x = 0.3;
    s.disc.light_y = -0.4;
  });
  EXPECT_EQ(e.target_found, e.n);
  EXPECT_LT(e.target_rms(), 0.1);
}

TEST(TrackerAccuracy, PlaneCaseOnTheTableEdge) {
  // The grain slides on the table: the table (grey 70) fills the image below a line
  // through the disc's bottom, and the tweezers' tip is near it too.
  const Errors e = run(sensor(2.0), 40, 5, [](sim_render::Scene& s) {
    s.table.enabled = true;
    const double v = s.disc.v + s.disc.radius;
    s.table.u0 = 0;
    s.table.v0 = v;
    s.table.u1 = 1280;
    s.table.v1 = v + 10.0;  // slightly tilted
  });
  EXPECT_EQ(e.target_found, e.n);
  EXPECT_EQ(e.tip_found, e.n);
  EXPECT_LT(e.target_rms(), 0.1);
  EXPECT_LT(e.tip_rms(), 0.5);
}

TEST(TrackerAccuracy, MotionBlurKeepsTheMidExposurePosition) {
  // 1 ms exposure at 2000 px/s: 2 px of blur. The truth is the mid-exposure position.
  sim_render::SensorConfig sc = sensor(2.0);
  const Errors e = run(sc, 40, 4, [](sim_render::Scene& s) {
    s.exposure_s = 0.001;
    s.disc.du = -2000.0;
    s.disc.dv = 600.0;
    s.tweezers.tip_du = s.tweezers.grip_du = 400.0;
  });
  EXPECT_EQ(e.target_found, e.n);
  EXPECT_EQ(e.tip_found, e.n);
  EXPECT_LT(e.target_rms(), 0.1);
  EXPECT_LT(e.tip_rms(), 0.5);
}

}  // namespace
}  // namespace tweezers::tracker
