#include <gtest/gtest.h>

#include "services/servo/intercept.hpp"

namespace tweezers::servo {
namespace {

constexpr double kG = 46500.0;  // ~9.81 m/s^2 at 4740 px/m

InterceptParams params() {
  return {.gravity_px_s2 = kG, .meet_v_px = 940.0, .min_samples = 3};
}

// A grain entering at (u0, v0) moving at (du, dv0), falling; one 2 ms frame per sample.
struct Fall {
  double u0 = 640.0, v0 = 30.0, du = -50.0, dv0 = 4500.0;
  double u(double t) const { return u0 + du * t; }
  double v(double t) const { return v0 + dv0 * t + 0.5 * kG * t * t; }
  double dv(double t) const { return dv0 + kG * t; }
};

TEST(Intercept, NoPlanBeforeEnoughFrames) {
  InterceptPlanner p(params());
  const Fall f;
  p.add(f.u(0.0), f.v(0.0), 0.0);
  p.add(f.u(0.002), f.v(0.002), 0.002);
  EXPECT_FALSE(p.reference(0.002, 770.0).valid);
  double u, v, du, dv;
  EXPECT_FALSE(p.predict(0.1, u, v, du, dv));
  p.add(f.u(0.004), f.v(0.004), 0.004);
  EXPECT_TRUE(p.reference(0.004, 770.0).valid);
}

TEST(Intercept, PredictsTheFallFromItsFramesWithGravityKnown) {
  InterceptPlanner p(params());
  const Fall f;
  for (int i = 0; i < 5; ++i) p.add(f.u(0.002 * i), f.v(0.002 * i), 0.002 * i);
  double u, v, du, dv;
  ASSERT_TRUE(p.predict(0.12, u, v, du, dv));
  EXPECT_NEAR(u, f.u(0.12), 1e-6);
  EXPECT_NEAR(v, f.v(0.12), 1e-6);
  EXPECT_NEAR(du, f.du, 1e-6);
  EXPECT_NEAR(dv, f.dv(0.12), 1e-6);
}

TEST(Intercept, TipWaitsThenArrivesAtTheMeetingRowAtTheGrainsSpeed) {
  InterceptPlanner p(params());
  const Fall f;
  for (int i = 0; i < 4; ++i) p.add(f.u(0.002 * i), f.v(0.002 * i), 0.002 * i);
  const double tip_v0 = 770.0;
  const InterceptRef now = p.reference(0.006, tip_v0);
  ASSERT_TRUE(now.valid);
  // The grain's row reaches 940 px at t_meet.
  EXPECT_NEAR(f.v(now.t_meet), 940.0, 1e-6);
  ASSERT_GT(now.t_start, 0.006);
  EXPECT_LT(now.t_start, now.t_meet);
  // Waiting: the tip stays on its row, u follows the grain.
  EXPECT_DOUBLE_EQ(now.v, tip_v0);
  EXPECT_DOUBLE_EQ(now.dv, 0.0);
  EXPECT_NEAR(now.u, f.u(0.006), 1e-6);
  // Just before meeting: at the grain's place and speed (constant acceleration from rest).
  const double t = now.t_meet - 1e-9;
  const InterceptRef end = p.reference(t, tip_v0);
  EXPECT_NEAR(end.v, 940.0, 1e-3);
  EXPECT_NEAR(end.dv, f.dv(now.t_meet), 1e-3);
  EXPECT_NEAR(end.accel * (now.t_meet - now.t_start), f.dv(now.t_meet), 1e-6);
  // The plan is one descent: position and speed only grow between start and meeting.
  double last_v = tip_v0, last_dv = 0.0;
  for (double s = now.t_start; s < now.t_meet; s += 0.002) {
    const InterceptRef r = p.reference(s, tip_v0);
    EXPECT_GE(r.v, last_v);
    EXPECT_GE(r.dv, last_dv);
    last_v = r.v;
    last_dv = r.dv;
  }
}

TEST(Intercept, AfterTheMeetingTimeTheReferenceIsTheGrain) {
  InterceptPlanner p(params());
  const Fall f;
  for (int i = 0; i < 4; ++i) p.add(f.u(0.002 * i), f.v(0.002 * i), 0.002 * i);
  const double t_meet = p.reference(0.006, 770.0).t_meet;
  const InterceptRef r = p.reference(t_meet + 0.01, 770.0);
  EXPECT_NEAR(r.v, f.v(t_meet + 0.01), 1e-6);
  EXPECT_NEAR(r.dv, f.dv(t_meet + 0.01), 1e-6);
}

TEST(Intercept, ResetForgetsTheGrain) {
  InterceptPlanner p(params());
  const Fall f;
  for (int i = 0; i < 4; ++i) p.add(f.u(0.002 * i), f.v(0.002 * i), 0.002 * i);
  p.reset();
  EXPECT_EQ(p.samples(), 0);
  EXPECT_FALSE(p.reference(0.01, 770.0).valid);
}

}  // namespace
}  // namespace tweezers::servo
