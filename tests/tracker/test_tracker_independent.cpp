// The tracker on frames from the independent source (tests/tracker/independent_frames):
// what it publishes (filtered u, v at the exposure's start, velocities, validity), not
// only what it measures, against the exact truth; the default configuration throughout
// (tip.from: auto), so nothing here is tuned per case.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "services/tracker/tracker.hpp"
#include "tests/tracker/independent_frames.hpp"
#include "tests/tracker/sequence_errors.hpp"

namespace tweezers::tracker {
namespace {

using testing::IndependentSequence;
using testing::Parabola;
using testing::SequenceConfig;

constexpr double kTargetRms = 0.05;  // px, published
constexpr double kTipRms = 0.3;
constexpr double kMaxError = 1.0;  // no valid feature farther off

// The reference scene: a disc of 9-13 px radius at ~10 px/frame on a parabola
// (0.1 px/frame^2), the tweezers from the right, their tip 25 px beside it, wobbling.
SequenceConfig issue_scene(double radius = 11.0, std::uint64_t seed = 1) {
  SequenceConfig c;
  c.path = Parabola{.u0 = 300, .v0 = 650, .du = 10.0, .dv = -3.0, .au = -0.02, .av = 0.1};
  c.radius = radius;
  c.seed = seed;
  return c;
}

void expect_published(const testing::SequenceErrors& e, const std::string& what) {
  SCOPED_TRACE(what + ": " + e.summary());
  EXPECT_GE(e.target.valid, 0.95 * e.target.frames);
  EXPECT_GE(e.tip.valid, 0.95 * e.tip.frames);
  EXPECT_LE(e.target.published.rms(), kTargetRms);
  EXPECT_LE(e.target.published.max, kMaxError);
  EXPECT_LE(e.tip.published.rms(), kTipRms);
  EXPECT_LE(e.tip.published.max, kMaxError);
  EXPECT_EQ(e.target_restarts, 0U);
  EXPECT_EQ(e.tip_restarts, 0U);
}

TEST(TrackerIndependent, PublishedFeaturesOnTheIssuesScene) {
  for (const double radius : {9.0, 11.0, 13.0}) {
    Tracker tracker(TrackerConfig{});
    IndependentSequence seq(issue_scene(radius, static_cast<std::uint64_t>(radius)));
    const auto e = testing::run_sequence(tracker, seq, 60);
    std::printf("radius %.0f: %s\n", radius, e.summary().c_str());
    expect_published(e, "radius " + std::to_string(radius));
    // The raw measurements too.
    EXPECT_LE(e.tip.measured.rms(), kTipRms);
    EXPECT_LE(e.tip.measured.max, kMaxError);
  }
}

TEST(TrackerIndependent, SpeedsUpTo15PxPerFrameFromEitherSideAtVariousAngles) {
  int n = 0;
  for (const double speed : {0.0, 4.0, 9.0, 15.0}) {
    for (const bool right : {false, true}) {
      for (const double angle : {-22.0, 8.0, 30.0}) {
        SequenceConfig c;
        // Away from the tweezers' side, so the silhouette stays in the frame.
        const double dir = right ? 1.0 : -1.0;
        const double frames = 50.0;
        c.path = Parabola{.u0 = 640 - dir * speed * frames * 0.45,
                          .v0 = 540 + 0.2 * speed * frames * 0.5,
                          .du = dir * speed * 0.9,
                          .dv = -speed * 0.4,
                          .au = -dir * 0.04,
                          .av = 0.12};
        c.from_right = right;
        c.angle_deg = angle;
        c.radius = 9.0 + n % 5;
        c.seed = 100 + static_cast<std::uint64_t>(n++);
        Tracker tracker(TrackerConfig{});
        const auto e = testing::run_sequence(tracker, IndependentSequence(c), 50);
        const std::string what = "speed " + std::to_string(speed) + (right ? " right" : " left") +
                                 " angle " + std::to_string(angle);
        std::printf("%s: %s\n", what.c_str(), e.summary().c_str());
        expect_published(e, what);
      }
    }
  }
}

TEST(TrackerIndependent, RawTipOnTaperedTipsOfVariousWidthsTapersAndAngles) {
  testing::ErrorStats all;
  int n = 0;
  for (const double half_width : {3.0, 7.0, 11.0}) {
    for (const double taper : {7.0, 12.0, 20.0, 40.0}) {
      for (const double angle : {-35.0, -12.0, 0.0, 18.0, 40.0}) {
        SequenceConfig c;
        c.path = Parabola{.u0 = 640, .v0 = 500, .du = 0.6, .dv = 0.3};
        c.from_right = n % 2 == 0;
        c.shaft_half_width = half_width;
        c.taper_half_angle_deg = taper;
        c.angle_deg = angle;
        c.seed = 500 + static_cast<std::uint64_t>(n++);
        // The shaft's width is the tweezers' (tip.shaft_width_px sets the scan step).
        TrackerConfig config;
        config.tip.shaft_width_px = 2.0 * half_width;
        config.acquisition.subsample =
            scan_step_for(config.target.min_radius_px, config.tip.shaft_width_px);
        Tracker tracker(config);
        const auto e = testing::run_sequence(tracker, IndependentSequence(c), 12, 0);
        SCOPED_TRACE("half width " + std::to_string(half_width) + " taper " +
                     std::to_string(taper) + " angle " + std::to_string(angle) + ": " +
                     e.summary());
        EXPECT_EQ(e.tip.valid, e.tip.frames);
        // The thinnest point (7 degrees) loses only 0.25 px of width per px of length, so
        // a width error moves its apex four times as far: a case may exceed the target
        // there (known limit; test_tracker_thin_tips). Every other case meets it.
        EXPECT_LE(e.tip.measured.rms(), taper < 10.0 ? 0.5 : kTipRms);
        EXPECT_LE(e.tip.measured.max, kMaxError);
        all.sq += e.tip.measured.sq;
        all.n += e.tip.measured.n;
        all.max = std::max(all.max, e.tip.measured.max);
      }
    }
  }
  std::printf("raw tip over %d cases: rms %.3f px, max %.3f px\n", n, all.rms(), all.max);
  EXPECT_LE(all.rms(), kTipRms);
  EXPECT_LE(all.max, kMaxError);
}

TEST(TrackerIndependent, VelocitiesAreRightFromTheSecondFrameOfATrack) {
  for (const double speed : {5.0, 10.0, 15.0}) {
    SequenceConfig c = issue_scene();
    c.path.du = speed;
    c.path.dv = -0.5 * speed;
    Tracker tracker(TrackerConfig{});
    const IndependentSequence seq(c);
    TrackerOutput out;
    for (int k = 0; k < 6; ++k) {
      const auto f = seq.frame(k);
      tracker.step(f.view(), f.stamp_ns, out, f.exposure_us);
      ASSERT_TRUE(out.target.valid) << k;
      ASSERT_TRUE(out.tip.valid) << k;
      if (k == 0) continue;
      SCOPED_TRACE("speed " + std::to_string(speed) + " frame " + std::to_string(k));
      // 1 px/frame = 1000 px/s; a two-frame difference carries half a frame of the
      // acceleration (0.05 px/frame) and the measurements' noise.
      EXPECT_NEAR(out.target.du, f.target_start.du, 150.0);
      EXPECT_NEAR(out.target.dv, f.target_start.dv, 150.0);
      EXPECT_NEAR(out.tip.du, f.tip_start.du, 700.0);
      EXPECT_NEAR(out.tip.dv, f.tip_start.dv, 700.0);
    }
  }
}

TEST(TrackerIndependent, TheTweezersSideIsFoundFromTheImage) {
  for (const bool right : {false, true}) {
    SequenceConfig c = issue_scene();
    c.from_right = right;
    c.path = Parabola{.u0 = 640, .v0 = 500, .du = right ? 2.0 : -2.0};
    Tracker tracker(TrackerConfig{});
    const auto e = testing::run_sequence(tracker, IndependentSequence(c), 20);
    SCOPED_TRACE(e.summary());
    EXPECT_EQ(e.tip.valid, e.tip.frames) << (right ? "right" : "left");
    EXPECT_LE(e.tip.measured.max, kMaxError);
  }
}

TEST(TrackerIndependent, ThePublishedStandardDeviationIsHonest) {
  Tracker tracker(TrackerConfig{});
  const auto e = testing::run_sequence(tracker, IndependentSequence(issue_scene()), 80, 3);
  SCOPED_TRACE(e.summary());
  // Error over sd, per axis: about 1 when the sd is right; far below, it is pessimistic,
  // far above, optimistic.
  const double target = e.target.normalised.rms() / std::sqrt(2.0);
  const double tip = e.tip.normalised.rms() / std::sqrt(2.0);
  std::printf("normalised error per axis: target %.2f tip %.2f\n", target, tip);
  EXPECT_GT(target, 0.2);
  EXPECT_LT(target, 3.0);
  EXPECT_GT(tip, 0.2);
  EXPECT_LT(tip, 3.0);
}

TEST(TrackerIndependent, AJumpRestartsTheTrackOnceAndIsCounted) {
  SequenceConfig c = issue_scene();
  c.tweezers = false;
  c.path = Parabola{.u0 = 500, .v0 = 500, .du = 4.0};
  const IndependentSequence before(c);
  c.path.u0 += 60.0;  // the same motion, 60 px further on from frame 20
  c.path.v0 -= 25.0;
  const IndependentSequence after(c);
  Tracker tracker(TrackerConfig{});
  TrackerOutput out;
  int invalid = 0;
  for (int k = 0; k < 40; ++k) {
    const auto f = (k < 20 ? before : after).frame(k);
    tracker.step(f.view(), f.stamp_ns, out, f.exposure_us);
    if (!out.target.valid) {
      ++invalid;
      continue;
    }
    EXPECT_LE(std::hypot(out.target.u - f.target_start.u, out.target.v - f.target_start.v),
              kMaxError)
        << k;
  }
  EXPECT_EQ(out.target_restarts, 1U);
  EXPECT_LE(invalid, 1);                      // the first frame after the jump: refused by the gate
  EXPECT_NEAR(out.target.du, 4000.0, 150.0);  // the velocity was taken over, not zeroed
}

TEST(TrackerIndependent, ATargetLeavingThroughTheBorderIsNeverValidAndWrong) {
  SequenceConfig c = issue_scene();
  c.tweezers = false;
  c.path = Parabola{.u0 = 1180, .v0 = 400, .du = 6.0, .av = 0.05};
  Tracker tracker(TrackerConfig{});
  const auto e = testing::run_sequence(tracker, IndependentSequence(c), 40);
  SCOPED_TRACE(e.summary());
  EXPECT_GT(e.target.valid, 10);
  EXPECT_LE(e.target.published.max, kMaxError);
  EXPECT_LE(e.target.measured.max, kMaxError);
}

// A known limit, measured rather than hidden: a sphere lit 25 degrees off the camera's
// axis is measured ~0.1 px away from its centre (the half-way edge leans on the lit limb).
// Its features stay valid and within a pixel, and the published sd does not claim better
// than the filter knows.
TEST(TrackerIndependent, ObliqueLightBiasesTheTargetButNothingValidIsFarOff) {
  SequenceConfig c = issue_scene();
  c.light_x = -0.35;
  c.light_y = -0.3;
  Tracker tracker(TrackerConfig{});
  const auto e = testing::run_sequence(tracker, IndependentSequence(c), 40);
  std::printf("oblique light: %s\n", e.summary().c_str());
  SCOPED_TRACE(e.summary());
  EXPECT_GE(e.target.valid, 0.95 * e.target.frames);
  EXPECT_LE(e.target.measured.rms(), 0.25);
  EXPECT_LE(e.target.published.max, kMaxError);
  EXPECT_LE(e.tip.published.max, kMaxError);
}

}  // namespace
}  // namespace tweezers::tracker
