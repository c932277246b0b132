#include <gtest/gtest.h>

#include <cmath>

#include "services/servo/intercept.hpp"

namespace tweezers::servo {
namespace {

constexpr double kPxPerM = 4740.0;
constexpr double kG = 9.81 * kPxPerM;

// The tip: 20 m/s^2 down to 0.8 m/s; meeting no lower than row 940.
InterceptParams params() {
  return {.gravity_px_s2 = kG,
          .meet_v_px = 940.0,
          .accel_px_s2 = 20.0 * kPxPerM,
          .speed_px_s = 0.8 * kPxPerM,
          .min_samples = 3};
}

// A grain at (u0, v0) moving at (du, dv0) at t = 0, falling; one 2 ms frame per sample.
struct Fall {
  double u0 = 640.0, v0 = 30.0, du = -50.0, dv0 = 4500.0;
  double u(double t) const { return u0 + du * t; }
  double v(double t) const { return v0 + dv0 * t + 0.5 * kG * t * t; }
  double dv(double t) const { return dv0 + kG * t; }
  void feed(InterceptPlanner& p, int frames) const {
    for (int i = 0; i < frames; ++i) p.add(u(0.002 * i), v(0.002 * i), 0.002 * i);
  }
};

TEST(Intercept, NoPlanBeforeEnoughFrames) {
  InterceptPlanner p(params());
  const Fall f;
  f.feed(p, 2);
  EXPECT_FALSE(p.reference(0.002, 770.0).valid);
  double u, v, du, dv;
  EXPECT_FALSE(p.predict(0.1, u, v, du, dv));
  p.add(f.u(0.004), f.v(0.004), 0.004);
  EXPECT_TRUE(p.reference(0.004, 770.0).valid);
}

TEST(Intercept, PredictsTheFallFromItsFramesWithGravityKnown) {
  InterceptPlanner p(params());
  const Fall f;
  f.feed(p, 5);
  double u, v, du, dv;
  ASSERT_TRUE(p.predict(0.12, u, v, du, dv));
  EXPECT_NEAR(u, f.u(0.12), 1e-6);
  EXPECT_NEAR(v, f.v(0.12), 1e-6);
  EXPECT_NEAR(du, f.du, 1e-6);
  EXPECT_NEAR(dv, f.dv(0.12), 1e-6);
}

// A grain dropped from rest 75 px (1.6 cm) above the tip: the tip can reach its speed,
// so the plan waits, then arrives on the grain's row at nearly its speed.
TEST(Intercept, SlowGrainIsMetAtItsSpeedAfterAWait) {
  InterceptPlanner p(params());
  const Fall f{.u0 = 640.0, .v0 = 695.0, .du = 0.0, .dv0 = 0.0};
  const double tip_v0 = 770.0;
  f.feed(p, 4);
  const InterceptRef now = p.reference(0.006, tip_v0);
  ASSERT_TRUE(now.valid);
  EXPECT_GT(now.t_start, 0.006);
  EXPECT_LT(now.t_start, now.t_meet);
  EXPECT_LT(std::abs(now.grain_speed - now.meet_speed), 0.05 * kPxPerM);  // < 5 cm/s
  EXPECT_LE(f.v(now.t_meet), 940.0 + 1.0);
  // Waiting: the tip holds its row, u follows the grain.
  EXPECT_DOUBLE_EQ(now.v, tip_v0);
  EXPECT_DOUBLE_EQ(now.dv, 0.0);
  EXPECT_NEAR(now.u, f.u(0.006), 1e-6);
  // Just before the meeting: on the grain's row at the planned speed (re-planned there, on
  // a 1 ms grid of candidate meetings that starts at the call's time: within a step).
  const InterceptRef end = p.reference(now.t_meet - 1e-9, tip_v0);
  EXPECT_NEAR(end.v, f.v(now.t_meet), 0.001 * f.dv(now.t_meet));
  EXPECT_NEAR(end.dv, now.meet_speed, 0.01 * now.meet_speed);
  // One descent: position and speed never decrease, speed within the tip's.
  double last_v = tip_v0, last_dv = 0.0;
  for (double s = now.t_start; s < now.t_meet; s += 0.002) {
    const InterceptRef r = p.reference(s, tip_v0);
    EXPECT_GE(r.v, last_v - 1e-9);
    EXPECT_GE(r.dv, last_dv - 1e-9);
    EXPECT_LE(r.dv, params().speed_px_s + 1e-9);
    last_v = r.v;
    last_dv = r.dv;
  }
}

// The paper's drop (20 cm from rest, entering the view at ~0.9 m/s): faster than the tip
// can go, so the best meeting is the lowest row at the tip's top speed, and the plan says
// how far short it falls.
TEST(Intercept, FastGrainIsMetAsLowAsAllowedAtTheTipsTopSpeed) {
  InterceptPlanner p(params());
  const Fall f{.u0 = 640.0, .v0 = 30.0, .du = 0.0, .dv0 = 0.9 * kPxPerM};
  f.feed(p, 4);
  const InterceptRef r = p.reference(0.006, 770.0);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.meet_speed, params().speed_px_s, 1e-9);
  EXPECT_NEAR(f.v(r.t_meet), 940.0, 0.05 * f.dv(r.t_meet));  // within a millisecond's fall
  EXPECT_GT(r.grain_speed - r.meet_speed, 1.0 * kPxPerM);    // > 1 m/s faster than the tip
}

TEST(Intercept, AfterTheMeetingTimeTheReferenceIsTheGrain) {
  InterceptPlanner p(params());
  const Fall f{.u0 = 640.0, .v0 = 695.0, .du = 0.0, .dv0 = 0.0};
  f.feed(p, 4);
  const double t_meet = p.reference(0.006, 770.0).t_meet;
  const InterceptRef r = p.reference(t_meet + 0.01, 770.0);
  EXPECT_NEAR(r.v, f.v(t_meet + 0.01), 1e-6);
  EXPECT_NEAR(r.dv, f.dv(t_meet + 0.01), 1e-6);
}

TEST(Intercept, ResetForgetsTheGrain) {
  InterceptPlanner p(params());
  const Fall f;
  f.feed(p, 4);
  p.reset();
  EXPECT_EQ(p.samples(), 0);
  EXPECT_FALSE(p.reference(0.01, 770.0).valid);
}

}  // namespace
}  // namespace tweezers::servo
