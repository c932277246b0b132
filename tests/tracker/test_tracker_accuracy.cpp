// Sub-pixel accuracy on rendered frames with sensor noise: the issue's figures are
// target < 0.1 px RMS and tip < 0.5 px RMS at noise sigma 2.
#include <gtest/gtest.h>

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
    if (tweak) tweak(s);
    const auto f = render(renderer, s);
    tracker.reset();
    TrackerOutput out;
    EXPECT_EQ(tracker.step(f.view(), 1000, out), StepStatus::kOk);
    ++e.n;
    if (out.target.valid) {
      const double d =
          std::hypot(out.target.measured_u - s.disc.u, out.target.measured_v - s.disc.v);
      e.target_sq += d * d;
      e.target_max = std::max(e.target_max, d);
      ++e.target_found;
    }
    if (out.tip.valid) {
      const double d =
          std::hypot(out.tip.measured_u - s.tweezers.tip_u, out.tip.measured_v - s.tweezers.tip_v);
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

}  // namespace
}  // namespace tweezers::tracker
