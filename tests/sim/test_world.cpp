#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "world_fixture.hpp"

namespace tweezers::sim {
namespace {

using testing::fixed;
using testing::WorldFixture;

constexpr double kG = 9.81;

// An upward shot whose apex lies `behind` metres behind the tip point, between the arms,
// `above` metres above it.
Scenario apex_at_tip(const WorldFixture& f, double behind, double above) {
  Scenario s = testing::upward_scenario();
  const Eigen::Vector3d at = f.tip0 - behind * f.tool_x();
  const double rise = 0.2 + (at.z() - f.tip0.z()) + above;
  s.start_x = fixed(at.x() - f.tip0.x());
  s.start_y = fixed(0.0);
  s.start_z = fixed(-0.2);
  s.vel_z = fixed(std::sqrt(2.0 * kG * rise));
  return s;
}

double apex_time(const Scenario& s) {
  return s.vel_z.lo / kG;
}

// Closes so the arms reach the grain's diameter `lead` seconds before time t.
void close_at(WorldFixture& f, double t_touch) {
  // Squeeze from the initial value to the force that leaves a 10 mm gap, at squeeze_rate.
  const double at_contact = 3.0 + 200.0 * (0.015 - 0.010);
  const double ramp = (at_contact - f.params.initial_grip_force) / f.params.squeeze_rate;
  f.world.run_until(t_touch - ramp);
  f.world.set_command(f.hold(0.0, true));
}

TEST(World, GraspNearTheApexIsGrasped) {
  WorldFixture f;
  const Scenario s = apex_at_tip(f, 0.005, 0.0);
  f.world.reset(s, 1);
  f.world.set_command(f.hold(f.params.initial_grip_force, false));
  close_at(f, apex_time(s));
  f.world.run_until(0.5);
  const Truth& t = f.world.truth();
  EXPECT_EQ(t.outcome, Outcome::kGrasped) << outcome_name(t.outcome);
  EXPECT_GT(t.first_visible_time, 0.0);
  EXPECT_LT(t.outcome_time - t.first_visible_time, 0.3);
  // Held: the grain moves with the tips.
  EXPECT_LT((t.target_pos - t.tip_pos).norm(), 0.015);
  EXPECT_NEAR(t.tip_gap, 0.010, 1e-9);
}

TEST(World, ClosingOnAFastGrainFlipsIt) {
  WorldFixture f;
  // Apex 6 cm above: the grain crosses the arms at about 1.1 m/s.
  const Scenario s = apex_at_tip(f, 0.005, 0.06);
  f.world.reset(s, 1);
  const double t_cross = (s.vel_z.lo - std::sqrt(2.0 * kG * 0.06)) / kG;
  close_at(f, t_cross);
  f.world.run_until(0.5);
  EXPECT_EQ(f.world.truth().outcome, Outcome::kFlipped) << outcome_name(f.world.truth().outcome);
}

TEST(World, ClosingLongBeforeTheGrainArrivesMisses) {
  WorldFixture f;
  const Scenario s = apex_at_tip(f, 0.005, 0.0);
  f.world.reset(s, 1);
  f.world.run_until(0.07);  // visible, still far below
  f.world.set_command(f.hold(0.0, true));
  f.world.run_until(0.5);
  EXPECT_EQ(f.world.truth().outcome, Outcome::kMissed) << outcome_name(f.world.truth().outcome);
  EXPECT_LT(f.world.truth().outcome_time, 0.2);
}

TEST(World, OpeningAfterTheCatchDropsTheGrain) {
  WorldFixture f;
  const Scenario s = apex_at_tip(f, 0.005, 0.0);
  f.world.reset(s, 1);
  close_at(f, apex_time(s));
  f.world.run_until(apex_time(s) + 0.03);
  ASSERT_TRUE(f.world.truth().held);
  f.world.set_command(f.hold(0.0, false));
  f.world.run_until(0.5);
  EXPECT_EQ(f.world.truth().outcome, Outcome::kDropped) << outcome_name(f.world.truth().outcome);
}

TEST(World, DoingNothingTimesOut) {
  WorldFixture f;
  const Scenario s = apex_at_tip(f, 0.005, 0.0);
  f.world.reset(s, 1);
  f.world.run_until(0.6);
  const Truth& t = f.world.truth();
  EXPECT_EQ(t.outcome, Outcome::kTimeout) << outcome_name(t.outcome);
  EXPECT_NEAR(t.outcome_time - t.first_visible_time, s.window_s, 2 * f.params.substep_s);
}

TEST(World, ServoGivingUpIsLost) {
  WorldFixture f;
  f.world.reset(apex_at_tip(f, 0.005, 0.0), 1);
  f.world.run_until(0.1);
  f.world.servo_gave_up();
  f.world.step();
  EXPECT_EQ(f.world.truth().outcome, Outcome::kLost);
}

TEST(World, GrainThatLeavesTheViewIsMissed) {
  WorldFixture f;
  Scenario s = apex_at_tip(f, 0.005, 0.0);
  s.vel_x = fixed(-1.5);  // crosses the view sideways in well under the window
  f.world.reset(s, 1);
  f.world.run_until(0.6);
  EXPECT_EQ(f.world.truth().outcome, Outcome::kMissed) << outcome_name(f.world.truth().outcome);
}

Scenario plane(const WorldFixture& f) {
  Scenario s = testing::upward_scenario();
  s.kind = Case::kPlane;
  s.start_x = fixed(0.3);  // far away: the grain plays no part
  (void)f;
  return s;
}

struct Touchdown {
  bool soft_before = false;
  bool point_after = false;
  double angle_change = 0.0;
  double peak_table_force = 0.0;
  double min_tip_z = 0.0;
};

Touchdown lower_onto_table(double grip) {
  WorldFixture f;
  f.world.reset(plane(f), 1);
  Touchdown r;
  // Settle the squeeze first, so only the table changes the contact.
  f.world.set_command(f.hold(grip, false));
  f.world.run_until(0.1);
  const double angle0 = f.world.passive().grip_angle;
  r.soft_before = f.world.truth().contact == model::ContactState::kSoftFinger;
  r.min_tip_z = 1.0;
  double touched_at = -1.0;
  while (f.world.truth().t < 0.6) {
    const Truth& t = f.world.truth();
    const bool moving = touched_at < 0.0 || t.t < touched_at + 0.03;
    // Ramp the descent in over 0.1 s so the hand's own acceleration stays gentle.
    const double speed = -0.1 * std::min(1.0, (t.t - 0.1) / 0.1);
    f.world.set_command(moving ? f.tip_velocity({0.0, 0.0, speed}, grip) : f.hold(grip, false));
    for (int k = 0; k < 10; ++k) f.world.step();
    if (touched_at < 0.0 && !t.tip_on_table && t.contact != model::ContactState::kSoftFinger) {
      r.soft_before = false;
    }
    if (touched_at < 0.0 && t.tip_on_table) touched_at = t.t;
    r.peak_table_force = std::max(r.peak_table_force, t.table_force);
    r.min_tip_z = std::min(r.min_tip_z, t.tip_pos.z());
    if (touched_at >= 0.0 && t.contact == model::ContactState::kPoint) r.point_after = true;
    if (touched_at >= 0.0) r.angle_change = std::min(r.angle_change, t.passive_angle - angle0);
  }
  return r;
}

TEST(World, TouchdownSwitchesSoftFingerToPointAndTheTipSlidesUp) {
  const Touchdown light = lower_onto_table(5.0);
  EXPECT_TRUE(light.soft_before);
  EXPECT_TRUE(light.point_after);
  // The table turns the tweezers tip-up (grip angle decreases from its tilt down).
  EXPECT_LT(light.angle_change, -0.001);
  EXPECT_GT(light.min_tip_z, -0.002);
}

TEST(World, FirmGripMakesAHarderImpact) {
  const Touchdown light = lower_onto_table(5.0);
  const Touchdown firm = lower_onto_table(40.0);
  // The firm grip holds soft-finger against the reaction, so the tip is driven into the
  // table instead of swinging up: a larger peak force and a deeper (penalty) contact.
  EXPECT_GT(firm.peak_table_force, 1.3 * light.peak_table_force);
  EXPECT_LT(firm.min_tip_z, light.min_tip_z);
}

TEST(World, SharpHandAccelerationSwitchesToPointContactAndAGentleOneDoesNot) {
  for (const double speed : {0.02, 2.0}) {
    WorldFixture f;
    Scenario s = testing::upward_scenario();
    s.start_x = fixed(0.3);
    f.world.reset(s, 1);
    f.world.set_command(f.hold(3.5, false));
    f.world.run_until(0.05);
    ASSERT_EQ(f.world.truth().contact, model::ContactState::kSoftFinger);
    bool point = false;
    for (int i = 0; i < 200; ++i) {
      f.world.set_command(f.tip_velocity({0.0, 0.0, speed}, 3.5));
      f.world.step();
      point = point || f.world.truth().contact == model::ContactState::kPoint;
    }
    EXPECT_EQ(point, speed > 1.0) << "tip speed step " << speed;
  }
}

TEST(World, HeldInTheAirTheToolStaysInSoftFinger) {
  WorldFixture f;
  Scenario s = testing::upward_scenario();
  s.start_x = fixed(0.3);
  f.world.reset(s, 1);
  f.world.set_command(f.hold(3.5, false));
  f.world.run_until(0.2);
  EXPECT_EQ(f.world.truth().contact, model::ContactState::kSoftFinger);
  EXPECT_EQ(f.world.passive().grip_angle, 0.0);
}

TEST(World, ALightGripLetsGravitySwingTheTweezers) {
  WorldFixture f;
  Scenario s = testing::upward_scenario();
  s.start_x = fixed(0.3);
  f.world.reset(s, 1);
  f.world.set_command(f.hold(0.3, false));
  f.world.run_until(0.1);
  EXPECT_GT(f.world.passive().grip_angle, 0.1);  // tip falls: tilts further down
}

std::vector<double> record(std::uint64_t seed) {
  WorldFixture f;
  Scenario s = testing::upward_scenario();
  s.start_x = {0.0, 0.03};
  s.start_y = {-0.003, 0.003};
  s.start_z = fixed(-0.2);
  s.vel_x = {-0.1, 0.0};
  s.vel_z = {2.0, 2.2};
  f.world.reset(s, seed);
  std::vector<double> out;
  for (int frame = 0; frame < 150; ++frame) {
    // A scripted "servo": follow the grain's height, close at frame 100.
    const Truth& t = f.world.truth();
    HandCommand c = f.tip_velocity({0.0, 0.0, 5.0 * (t.target_pos.z() - t.tip_pos.z())}, 2.9);
    c.close = frame >= 100;
    f.world.set_command(c);
    for (int k = 0; k < 20; ++k) f.world.step();
    const Truth& u = f.world.truth();
    const double row[] = {u.t,
                          u.target_pos.x(),
                          u.target_pos.y(),
                          u.target_pos.z(),
                          u.tip_pos.x(),
                          u.tip_pos.z(),
                          u.passive_angle,
                          u.squeeze,
                          u.tip_gap,
                          static_cast<double>(u.outcome)};
    out.insert(out.end(), std::begin(row), std::end(row));
  }
  return out;
}

TEST(World, SameSeedGivesByteIdenticalTruth) {
  const auto a = record(11), b = record(11), c = record(12);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace tweezers::sim
