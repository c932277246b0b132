// Tracking over sequences: ROI tracking, velocities, re-acquisition, ROI frames, the
// tips closing on the grain, and step() allocating nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "services/tracker/tracker.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/tracker/scene_helper.hpp"

namespace tweezers::tracker {
namespace {

using testing::render;
using testing::scene;
using testing::sensor;

constexpr std::uint64_t kPeriodNs = 1'000'000;  // 1 kHz

TEST(TrackerTracking, FollowsMovingFeaturesInTheRoiAndEstimatesVelocity) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  const double du = -2000.0, dv = 500.0;  // px/s: 2 and 0.5 px per frame
  const double tip_du = 800.0;
  int acquisitions = 0;
  TrackerOutput out;
  for (int k = 0; k < 60; ++k) {
    const double t = k * 1e-3;
    auto s = scene(1000 + du * t, 400 + dv * t, 22, 400 + tip_du * t, 600, k);
    const auto f = render(renderer, s);
    ASSERT_EQ(tracker.step(f.view(), 5'000'000 + k * kPeriodNs, out), StepStatus::kOk);
    ASSERT_TRUE(out.target.valid) << "frame " << k;
    ASSERT_TRUE(out.tip.valid) << "frame " << k;
    if (out.acquisition_ran) ++acquisitions;
    EXPECT_NEAR(out.target.measured_u, s.disc.u, 0.15);
    EXPECT_NEAR(out.tip.measured_u, s.tweezers.tip_u, 0.6);
  }
  // Only a track's first two frames scan the whole image (the second's prediction is too
  // uncertain for an ROI until a velocity is known).
  EXPECT_EQ(acquisitions, 2);
  EXPECT_NEAR(out.target.du, du, 50.0);
  EXPECT_NEAR(out.target.dv, dv, 50.0);
  EXPECT_NEAR(out.tip.du, tip_du, 100.0);
  EXPECT_NEAR(out.tip.dv, 0.0, 100.0);
}

TEST(TrackerTracking, KeepsTheTipWhenItReversesPastThePrediction) {
  // At a reversal the prediction overshoots the tip, so the first cross-sections cut
  // the thin point: the tip must still be found in its ROI, not re-acquired.
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  int acquisitions = 0, invalid = 0;
  for (int k = 0; k < 30; ++k) {
    const double tip_u = 500.0 + 2.5 * (k < 15 ? k : 30 - k);
    const auto f = render(renderer, scene(1000, 300, 22, tip_u, 600, k));
    tracker.step(f.view(), static_cast<std::uint64_t>(k) * kPeriodNs, out);
    // An instant reversal (5 px/frame of velocity) is beyond the gate: the frame after it
    // is refused (invalid, not wrong), then the track restarts with the new velocity.
    if (!out.tip.valid) {
      ++invalid;
      continue;
    }
    EXPECT_NEAR(out.tip.measured_u, tip_u, 0.5) << k;
    if (out.acquisition_ran) ++acquisitions;
  }
  EXPECT_LE(invalid, 1);
  EXPECT_LE(acquisitions, 3);
}

TEST(TrackerTracking, PredictsAcrossTheConfiguredLatency) {
  sim_render::Renderer renderer(sensor(0.0));
  TrackerConfig config;
  config.filter.predict_s = 0.004;
  Tracker tracker(config);
  TrackerOutput out;
  for (int k = 0; k < 60; ++k) {
    auto s = scene(900 - 1.5 * k, 500, 22, 300, 600, k);
    const auto f = render(renderer, s);
    tracker.step(f.view(), k * kPeriodNs, out);
  }
  ASSERT_TRUE(out.target.valid);
  // 4 ms ahead at -1500 px/s: 6 px ahead of the measurement.
  EXPECT_NEAR(out.target.u - out.target.measured_u, -6.0, 0.3);
}

TEST(TrackerTracking, MotionBlurIsMeasuredAtMidExposureAndReportedAtItsStart) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  const double du = -3000.0;  // px/s; 1 ms exposure: 3 px of blur
  double u0 = 0;
  for (int k = 0; k < 40; ++k) {
    u0 = 1000.0 + du * k * 1e-3;  // position at the start of frame k's exposure
    auto s = scene(u0, 500, 22, 300, 600, k);
    s.exposure_s = 0.001;
    s.disc.du = du;
    const auto f = render(renderer, s);
    tracker.step(f.view(), static_cast<std::uint64_t>(k) * kPeriodNs, out, 1000);
    ASSERT_TRUE(out.target.valid) << k;
    EXPECT_NEAR(out.target.measured_u, u0 + du * 0.0005, 0.1) << k;
  }
  EXPECT_NEAR(out.target.u, u0, 0.2);  // the frame's stamp is the exposure start
  EXPECT_NEAR(out.target.du, du, 60.0);
}

// A grain thrown up into the view from below its bottom edge, as in the sim's upward case
// (500 Hz, ~5500 px/s, decelerating under gravity: ~46500 px/s^2 at the tips' depth),
// first only partly visible. Its velocity is right from the track's second frame, so the
// servo's case detection could read it (it reads positions: services/servo/strategy.hpp).
TEST(TrackerTracking, AGrainEnteringTheViewHasItsVelocityFromItsSecondFrame) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  constexpr double kPeriod = 0.002, kV0 = -5500.0, kG = 46500.0, kStart = 1024.0 + 12.0;
  int valid = 0;
  char reported[256] = "";
  int used = 0;
  for (int k = 0; k < 12; ++k) {
    const double t = k * kPeriod;
    auto s = scene(700.0, kStart + kV0 * t + 0.5 * kG * t * t, 24, 300, 600, k);
    s.exposure_s = 0.0003;
    s.disc.dv = kV0 + kG * t;
    const auto f = render(renderer, s);
    tracker.step(f.view(), static_cast<std::uint64_t>(k) * 2 * kPeriodNs, out, 300);
    if (!out.target.valid) {
      EXPECT_EQ(valid, 0) << "frame " << k << ": lost once found";
      continue;
    }
    used += std::snprintf(reported + used, sizeof reported - static_cast<std::size_t>(used),
                          " %.0f", out.target.dv);
    if (valid++ == 0) continue;
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_NEAR(out.target.dv, s.disc.dv, 300.0);
    EXPECT_NEAR(out.target.du, 0.0, 300.0);
    EXPECT_NEAR(out.target.v, s.disc.v, 0.5);
  }
  std::printf("entering grain: dv from its first valid frame:%s px/s\n", reported);
  EXPECT_GE(valid, 9);
  EXPECT_EQ(out.target_restarts, 0U);
}

TEST(TrackerTracking, ReacquiresTheTargetAfterItLeavesAndReentersTheView) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  int k = 0;
  auto frame = [&](double u) {
    auto s = scene(u, 500, 22, 300, 600, k);
    s.disc.enabled = u > -100.0;
    const auto f = render(renderer, s);
    tracker.step(f.view(), static_cast<std::uint64_t>(k) * kPeriodNs, out);
    ++k;
  };
  frame(800);
  ASSERT_TRUE(out.target.valid);
  EXPECT_TRUE(out.target.acquired);
  frame(800);  // the track's second frame acquires too
  frame(800);
  EXPECT_TRUE(out.target.valid);
  EXPECT_FALSE(out.acquisition_ran);
  for (int i = 0; i < 5; ++i) {
    frame(-1000);  // gone
    EXPECT_FALSE(out.target.valid);
    EXPECT_TRUE(out.acquisition_ran);
    EXPECT_TRUE(out.tip.valid);  // the tip stays tracked meanwhile
  }
  frame(1100);  // back, somewhere else
  ASSERT_TRUE(out.target.valid);
  EXPECT_TRUE(out.target.acquired);
  EXPECT_NEAR(out.target.measured_u, 1100, 0.15);
  EXPECT_NEAR(out.target.measured_v, 500, 0.15);
  // The filter restarted: no velocity dragged over from before the gap.
  EXPECT_NEAR(out.target.du, 0.0, 1.0);
  frame(1100);  // a new track's second frame: acquired again, its velocity now known
  EXPECT_TRUE(out.target.valid);
  frame(1100);
  EXPECT_TRUE(out.target.valid);
  EXPECT_FALSE(out.acquisition_ran);
}

TEST(TrackerTracking, ReportsFullSensorPixelsForRoiFrames) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  auto s = scene(700.3, 520.6, 21, 520.2, 610.9, 3);
  s.roi = sim_render::Roi{256, 300, 640, 480};
  s.tweezers.grip_u = 300;  // keep the silhouette's axis inside the ROI
  s.tweezers.grip_v = 500;
  const auto f = render(renderer, s);
  TrackerOutput out;
  ASSERT_EQ(tracker.step(f.view(), 0, out), StepStatus::kOk);
  ASSERT_TRUE(out.target.valid);
  ASSERT_TRUE(out.tip.valid);
  EXPECT_NEAR(out.target.measured_u, 700.3, 0.1);
  EXPECT_NEAR(out.target.measured_v, 520.6, 0.1);
  EXPECT_NEAR(out.tip.measured_u, 520.2, 0.5);
  EXPECT_NEAR(out.tip.measured_v, 610.9, 0.5);
}

TEST(TrackerTracking, MeasuresTheTargetWhileTheTipsCloseOnIt) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  // The tip approaches the disc and ends over it (the tweezers are in front).
  for (int k = 0; k <= 40; ++k) {
    const double tip_u = 560.0 + 2.0 * k;  // ends 10 px past the disc's centre
    auto s = scene(630, 520, 22, tip_u, 520, k);
    s.tweezers.grip_u = tip_u - 500;
    s.tweezers.grip_v = 380;
    const auto f = render(renderer, s);
    tracker.step(f.view(), static_cast<std::uint64_t>(k) * kPeriodNs, out);
    ASSERT_TRUE(out.target.valid) << "frame " << k;
    EXPECT_NEAR(out.target.measured_u, 630, 0.25) << "frame " << k;
    EXPECT_NEAR(out.target.measured_v, 520, 0.25) << "frame " << k;
    ASSERT_TRUE(out.tip.valid) << "frame " << k;
    EXPECT_NEAR(out.tip.measured_u, tip_u, 0.85) << "frame " << k;
  }
}

TEST(TrackerTracking, MarkerModeReportsTheMarkersCentreAsTheTip) {
  // A bright bead of radius 4 px just past the tweezers' point (drawn with the renderer's
  // disc, so this frame has no target).
  sim_render::Renderer renderer(sensor(2.0));
  TrackerConfig config;
  config.tip.marker = true;
  Tracker tracker(config);
  TrackerOutput out;
  for (int k = 0; k < 10; ++k) {
    auto s = scene(0, 0, 0, 500.0 + 1.5 * k, 600.0, k);
    const double ax = 500.0, ay = 150.0, norm = std::hypot(ax, ay);  // tip - grip
    s.disc.enabled = true;
    s.disc.radius = 4.0;
    s.disc.u = s.tweezers.tip_u + 5.5 * ax / norm;
    s.disc.v = s.tweezers.tip_v + 5.5 * ay / norm;
    const auto f = render(renderer, s);
    ASSERT_EQ(tracker.step(f.view(), static_cast<std::uint64_t>(k) * kPeriodNs, out),
              StepStatus::kOk);
    ASSERT_TRUE(out.tip.valid) << "frame " << k;
    EXPECT_NEAR(out.tip.measured_u, s.disc.u, 0.15) << "frame " << k;
    EXPECT_NEAR(out.tip.measured_v, s.disc.v, 0.15) << "frame " << k;
    EXPECT_FALSE(out.target.valid);  // a 4 px bead is no target
    if (k > 1) {
      EXPECT_FALSE(out.tip.acquired);
    }
  }
}

// A new trial (system/trial) resets the tracker: from then on it gives exactly what a new
// tracker gives on the same frames, although the previous trial's motion goes on.
TEST(TrackerTracking, ResetMakesTheOutputDependOnTheFollowingFramesOnly) {
  sim_render::Renderer renderer(sensor(2.0));
  TrackerConfig config;
  Tracker used(config), carried(config), fresh(config);
  TrackerOutput a, b, c;
  auto frame = [&](int k) {
    return render(renderer, scene(1000 - 2.0 * k, 400 + 0.5 * k, 22, 400 + 0.8 * k, 600, k));
  };
  for (int k = 0; k < 15; ++k) {
    const auto f = frame(k);
    ASSERT_EQ(used.step(f.view(), 5'000'000 + k * kPeriodNs, a), StepStatus::kOk);
    ASSERT_EQ(carried.step(f.view(), 5'000'000 + k * kPeriodNs, c), StepStatus::kOk);
  }
  ASSERT_TRUE(a.target.valid && a.tip.valid);
  used.reset();
  for (int k = 15; k < 25; ++k) {
    const auto f = frame(k);
    const std::uint64_t stamp = 5'000'000 + k * kPeriodNs;
    ASSERT_EQ(used.step(f.view(), stamp, a), StepStatus::kOk);
    ASSERT_EQ(fresh.step(f.view(), stamp, b), StepStatus::kOk);
    ASSERT_EQ(carried.step(f.view(), stamp, c), StepStatus::kOk);
    SCOPED_TRACE("frame " + std::to_string(k));
    for (const auto& [x, y] : {std::pair{a.target, b.target}, std::pair{a.tip, b.tip}}) {
      EXPECT_EQ(x.valid, y.valid);
      EXPECT_EQ(x.acquired, y.acquired);
      EXPECT_EQ(x.quality, y.quality);
      EXPECT_EQ(x.u, y.u);
      EXPECT_EQ(x.v, y.v);
      EXPECT_EQ(x.du, y.du);
      EXPECT_EQ(x.dv, y.dv);
      EXPECT_EQ(x.measured_u, y.measured_u);
      EXPECT_EQ(x.measured_v, y.measured_v);
    }
    EXPECT_EQ(a.target_radius_px, b.target_radius_px);
    EXPECT_EQ(a.tip_axis_u, b.tip_axis_u);
    EXPECT_EQ(a.background, b.background);
    EXPECT_EQ(a.acquisition_ran, b.acquisition_ran);
    if (k == 15) {
      // Without the reset the previous trial's track and velocity carry on.
      EXPECT_TRUE(a.target.acquired);
      EXPECT_EQ(a.target.du, 0.0);
      EXPECT_FALSE(c.target.acquired);
      EXPECT_LT(c.target.du, -1000.0);
    }
  }
}

TEST(TrackerTracking, RefusesEmptyAndOversizedImages) {
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  EXPECT_EQ(tracker.step(ImageView{}, 0, out), StepStatus::kEmptyImage);
  TrackerConfig small;
  small.max_width = 320;
  small.max_height = 240;
  Tracker small_tracker(small);
  std::vector<std::uint8_t> px(640 * 480, 90);
  EXPECT_EQ(small_tracker.step(ImageView{px.data(), 640, 480, 640, 0, 0}, 0, out),
            StepStatus::kTooLarge);
  // Tiny frames (smaller than the scan step) and uniform or saturated ones are processed
  // and simply contain nothing.
  for (const int size : {2, 5, 9, 17}) {
    for (const std::uint8_t grey : {0, 90, 255}) {
      std::vector<std::uint8_t> tiny(static_cast<std::size_t>(size * size), grey);
      ASSERT_EQ(tracker.step(ImageView{tiny.data(), size, size, size, 0, 0}, 0, out),
                StepStatus::kOk);
      EXPECT_FALSE(out.target.valid);
      EXPECT_FALSE(out.tip.valid);
    }
  }
}

TEST(TrackerTracking, StepAllocatesNothing) {
  sim_render::Renderer renderer(sensor(2.0));
  Tracker tracker(TrackerConfig{});
  std::vector<testing::TestFrame> frames;
  for (int k = 0; k < 20; ++k) {
    auto s = scene(900 - 3.0 * k, 500, 22, 300 + k, 600, k);
    s.disc.enabled = k < 8 || k > 12;  // lost and re-acquired in the middle
    frames.push_back(render(renderer, s));
  }
  TrackerOutput out;
  ASSERT_GT(tweezers::test::allocation_count(), 0);  // it does see this binary's allocations
  const tweezers::test::AllocationCounter counter;
  for (int rep = 0; rep < 10; ++rep) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      tracker.step(frames[k].view(), (rep * 20 + k) * kPeriodNs, out);
    }
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace tweezers::tracker
