#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/target.hpp"

namespace tweezers::sim {
namespace {

TargetParams air() {
  TargetParams p;
  p.table = false;
  return p;
}

TEST(Target, BallisticApexAndFlightTimeMatchClosedForm) {
  const TargetParams p = air();
  TargetState s;
  s.p = {0.1, 0.0, -0.2};
  s.v = {-0.3, 0.0, 2.1};
  const double dt = 1e-4;
  const double g = p.gravity;
  const double t_apex = 2.1 / g;
  const double z_apex = -0.2 + 2.1 * 2.1 / (2.0 * g);
  double max_z = s.p.z();
  double t_max = 0.0;
  double t = 0.0;
  int crossings = 0;
  double t_return = -1.0;
  while (t < 0.6) {
    const double z_before = s.p.z();
    step_target(p, s, dt);
    t += dt;
    if (s.p.z() > max_z) {
      max_z = s.p.z();
      t_max = t;
    }
    if (z_before > -0.2 && s.p.z() <= -0.2 && crossings++ == 0) {
      // Interpolate the crossing within the step.
      t_return = t - dt * (-0.2 - s.p.z()) / (z_before - s.p.z());
    }
  }
  // Sampled every dt, the apex is found within one step of its true time.
  EXPECT_NEAR(t_max, t_apex, dt);
  EXPECT_NEAR(max_z, z_apex, 1e-7);
  EXPECT_NEAR(t_return, 2.0 * t_apex, 1e-6);
  // Exact integration: the position at t is the closed form to rounding.
  EXPECT_NEAR(s.p.x(), 0.1 - 0.3 * t, 1e-9);
  EXPECT_NEAR(s.p.z(), -0.2 + 2.1 * t - 0.5 * g * t * t, 1e-9);
}

TEST(Target, EnergyIsConservedInFlight) {
  const TargetParams p = air();
  TargetState s;
  s.v = {0.5, 0.1, 1.5};
  const double e0 = target_energy(p, s);
  for (int i = 0; i < 3000; ++i) step_target(p, s, 1e-4);
  EXPECT_NEAR(target_energy(p, s), e0, 1e-12);
}

TEST(Target, EnergyIsConservedOnTheFrictionlessPlane) {
  TargetParams p;
  p.table_friction = 0.0;
  TargetState s;
  s.p = {0.2, 0.001, p.radius};
  s.v = {-1.1, 0.02, 0.0};
  s.on_table = true;
  const double e0 = target_energy(p, s);
  for (int i = 0; i < 5000; ++i) step_target(p, s, 1e-4);
  EXPECT_DOUBLE_EQ(target_energy(p, s), e0);
  EXPECT_NEAR(s.p.x(), 0.2 - 1.1 * 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(s.p.z(), p.radius);
}

TEST(Target, FrictionStopsAtTheClosedFormDistanceAndDoesNotReverse) {
  TargetParams p;
  p.table_friction = 0.1;
  TargetState s;
  s.p = {0.2, 0.0, p.radius};
  s.v = {-0.4, 0.0, 0.0};
  s.on_table = true;
  for (int i = 0; i < 10000; ++i) step_target(p, s, 1e-4);
  const double dist = 0.4 * 0.4 / (2.0 * 0.1 * p.gravity);
  EXPECT_NEAR(s.p.x(), 0.2 - dist, 1e-9);
  EXPECT_EQ(s.v.x(), 0.0);
}

TEST(Target, FallingGrainBouncesThenRestsOnTheTable) {
  TargetParams p;
  p.restitution = 0.3;
  TargetState s;
  s.p = {0.0, 0.0, 0.05};
  for (int i = 0; i < 20000 && !s.on_table; ++i) {
    step_target(p, s, 1e-4);
    ASSERT_GE(s.p.z(), p.radius - 1e-12);
  }
  EXPECT_TRUE(s.on_table);
  EXPECT_DOUBLE_EQ(s.p.z(), p.radius);
  EXPECT_EQ(s.v.z(), 0.0);
}

TEST(Target, WithoutATableTheGrainFallsThroughZeroHeight) {
  const TargetParams p = air();
  TargetState s;
  s.p = {0.0, 0.0, 0.01};
  for (int i = 0; i < 1000; ++i) step_target(p, s, 1e-4);
  EXPECT_LT(s.p.z(), 0.0);
  EXPECT_FALSE(s.on_table);
}

}  // namespace
}  // namespace tweezers::sim
