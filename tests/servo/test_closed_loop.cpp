#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "loop_fixture.hpp"
#include "model/grip.hpp"

namespace tweezers::servo {
namespace {

using testing::Loop;
using testing::World;

void upward_no_close(ServoConfig& c) {
  c.strategy.fixed = Strategy::kUpward;
  c.grasp.on_target_px = 1e-9;  // keep servoing: this test is about the law alone
  c.grasp.timeout_s = 10.0;
}

// Least-squares slope of log|e| over time.
double decay_rate(const std::vector<double>& t, const std::vector<double>& e) {
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double l = std::log(e[i]);
    st += t[i], sl += l, stt += t[i] * t[i], stl += t[i] * l;
  }
  return -(n * stl - st * sl) / (n * stt - st * st);
}

TEST(ClosedLoop, ImageErrorDecaysAtTheGain) {
  const World w = World::load(upward_no_close);
  Loop loop(w);
  const Eigen::Vector2d start = loop.tip_uv();
  const double tu = start.x() + 25.0, tv = start.y() - 15.0;  // a still grain: phase II at once
  std::vector<double> ts, es;
  for (int i = 0; i < 150; ++i) {
    ASSERT_EQ(loop.step(true, tu, tv, 0.0, 0.0), StepResult::kOk) << i;
    const Eigen::Vector2d tip = loop.tip_uv();
    const double e = std::hypot(tu - tip.x(), tv - tip.y());
    if (i >= 3 && e > 0.05) {
      ts.push_back(i * loop.dt());
      es.push_back(e);
    }
  }
  ASSERT_GT(ts.size(), 20u);
  EXPECT_EQ(loop.status.phase, 2);
  EXPECT_EQ(loop.status.damping, 0.0);
  const double k = w.config.gain;
  // Discrete steps decay by (1 - k dt) per frame: the fitted continuous rate is
  // -ln(1 - k dt)/dt, within 5% of k at 500 Hz.
  EXPECT_NEAR(decay_rate(ts, es), k, 0.05 * k);
}

TEST(ClosedLoop, FollowsAMovingTargetWithFeedForward) {
  const World w = World::load(upward_no_close);
  Loop loop(w);
  const Eigen::Vector2d start = loop.tip_uv();
  const double du = -200.0, dv = 100.0;  // slow enough for phase II
  double u = start.x() + 20.0, v = start.y();
  for (int i = 0; i < 200; ++i) {
    loop.step(true, u, v, du, dv);
    u += du * loop.dt();
    v += dv * loop.dt();
  }
  const Eigen::Vector2d tip = loop.tip_uv();
  // With feed-forward the lag of a first-order loop vanishes: only the frame delay remains.
  EXPECT_LT(std::hypot(u - tip.x(), v - tip.y()), std::hypot(du, dv) * 2.0 * loop.dt());
}

TEST(ClosedLoop, PhaseOneMovesOnlyInUThenPhaseTwoServoesV) {
  const World w = World::load(upward_no_close);
  Loop loop(w);
  const Eigen::Vector2d start = loop.tip_uv();
  double u = start.x() + 30.0, v = start.y() + 60.0;  // grain below, rising fast
  double dv = -2400.0;
  const double decel = 9.81 * 4740.0;  // gravity in px/s^2 at the tips' depth
  int switched_at = -1, slow_at = -1;
  for (int i = 0; i < 60; ++i) {  // to just past the apex (52 ms)
    if (slow_at < 0 && std::abs(dv) < w.config.strategy.phase2_speed) slow_at = i;
    loop.step(true, u, v, 0.0, dv);
    if (loop.status.phase == 1) {
      EXPECT_NEAR(loop.tip_uv().y(), start.y(), 0.5) << "v moved in phase I at step " << i;
    } else if (switched_at < 0) {
      switched_at = i;
    }
    v += dv * loop.dt();
    dv += decel * loop.dt();
  }
  // The speed is measured from the positions over detect_frames frames (it lags the
  // instantaneous one by about half that window): the switch comes once the grain is
  // slow, within that window.
  ASSERT_GT(slow_at, 0);
  EXPECT_GE(switched_at, slow_at);
  EXPECT_LE(switched_at, slow_at + w.config.strategy.detect_frames);
  ASSERT_GT(switched_at, 0);
  // u was servoed in phase I: the tip is under the grain in u.
  const Eigen::Vector2d tip = loop.tip_uv();
  EXPECT_LT(std::abs(u - tip.x()), 3.0);
  // And in phase II v converges too.
  EXPECT_LT(std::abs(v - tip.y()), 10.0);
}

TEST(ClosedLoop, PlaneGainFollowsEq10AcrossTouchdown) {
  const World w = World::load([](ServoConfig& c) {
    c.strategy.fixed = Strategy::kPlane;
    c.grasp.on_target_px = 1e-3;
    c.grasp.timeout_s = 10.0;
  });
  Loop loop(w);
  const Eigen::Vector2d start = loop.tip_uv();
  double u = start.x() + 120.0;
  const double v = start.y() + 40.0;
  for (int i = 0; i < 40; ++i) {
    loop.step(true, u, v, -300.0, 0.0);
    u -= 300.0 * loop.dt();
  }
  // Rigid grip: the image moves fx/depth px per metre, which is b: k is unchanged.
  const double depth = w.camera.depth(loop.tip_xyz());
  const double b_true = w.camera.intrinsics().fx / depth;
  EXPECT_NEAR(loop.status.gain, eq10_gain(w.config.gain, b_true, w.config.plane), 0.5);
  // Touchdown: the tip now moves half as much in the image as the hand's motion says.
  loop.set_image_scale(0.5);
  for (int i = 0; i < 80; ++i) {
    loop.step(true, u, v, -300.0, 0.0);
    u -= 300.0 * loop.dt();
  }
  const double expected = eq10_gain(w.config.gain, 0.5 * b_true, w.config.plane);
  EXPECT_GT(expected, w.config.gain + 1.0);  // the test means something
  EXPECT_NEAR(loop.status.gain, expected, 0.03 * expected);
}

TEST(ClosedLoop, GripPerPhaseKeepsTheContactStateTheModelPredicts) {
  const World w = World::load();
  Loop loop(w);
  const GripForces& f = loop.controller().grip_forces();
  const model::GripModel& g = w.grip;
  // Plane: soft-finger while approaching in the air, point contact at touchdown.
  EXPECT_EQ(model::analyze_grip(g, f.plane, f.loads.plane_air).state,
            model::ContactState::kSoftFinger);
  EXPECT_EQ(model::analyze_grip(g, f.plane, f.loads.touchdown).state, model::ContactState::kPoint);
  // In the air: soft-finger under the worst acceleration, tips still open.
  EXPECT_EQ(model::analyze_grip(g, f.air, f.loads.air).state, model::ContactState::kSoftFinger);
  EXPECT_DOUBLE_EQ(g.spring.opening(f.air), g.spring.max_opening());
  EXPECT_DOUBLE_EQ(g.spring.opening(f.plane), g.spring.max_opening());
  // Closing: past the preload, the tips shut.
  EXPECT_EQ(g.spring.opening(f.close), 0.0);
  EXPECT_EQ(model::analyze_grip(g, f.close, f.loads.air).state, model::ContactState::kSoftFinger);
}

TEST(ClosedLoop, CommandsTheGripOfThePhase) {
  const World w = World::load([](ServoConfig& c) { c.strategy.fixed = Strategy::kPlane; });
  Loop plane(w);
  const Eigen::Vector2d s = plane.tip_uv();
  plane.step(true, s.x() + 50.0, s.y(), 0.0, 0.0);
  // The tip starts 35 mm over the table: the plane case holds the air grip until the
  // tip is low (plane.touch_height_m), so the approach does not swing the tool.
  ASSERT_GT(w.config.touch_height_m, 0.0);
  EXPECT_DOUBLE_EQ(plane.command.grip_force, plane.controller().grip_forces().air);
  EXPECT_FALSE(plane.command.close);

  // A grain standing still: the exponential law (the intercept plan predicts a fall).
  const World wd = World::load([](ServoConfig& c) {
    c.strategy.fixed = Strategy::kDownward;
    c.downward_meet_margin_px = 0.0;
  });
  Loop down(wd);
  down.set_grain_gap(0.010);
  const Eigen::Vector2d t = down.tip_uv();
  down.step(true, t.x() + 50.0, t.y(), 0.0, 0.0);
  EXPECT_DOUBLE_EQ(down.command.grip_force, down.controller().grip_forces().air);
  for (int i = 0; i < 120 && !down.command.close; ++i)
    down.step(true, t.x() + 50.0, t.y(), 0.0, 0.0);
  ASSERT_TRUE(down.command.close);
  EXPECT_DOUBLE_EQ(down.command.grip_force, down.controller().grip_forces().close);
}

TEST(ClosedLoop, PointContactIsEstimatedFromThePassiveJoint) {
  const World w = World::load([](ServoConfig& c) { c.strategy.fixed = Strategy::kPlane; });
  Loop loop(w);
  const Eigen::Vector2d s = loop.tip_uv();
  loop.step(true, s.x() + 50.0, s.y(), 0.0, 0.0);
  EXPECT_EQ(loop.status.contact, Contact::kSoftFinger);
  loop.set_passive(2.0 * w.config.contact_angle_tol);
  loop.step(true, s.x() + 50.0, s.y(), 0.0, 0.0);
  EXPECT_EQ(loop.status.contact, Contact::kPoint);
}

// The exponential downward law, kept for meet_margin_px: 0 (the intercept plan off).
TEST(ClosedLoop, DownwardGainMinimisesRelativeSpeedAtClosing) {
  const World w = World::load([](ServoConfig& c) {
    c.strategy.fixed = Strategy::kDownward;
    c.downward_meet_margin_px = 0.0;
  });
  Loop loop(w);
  const Eigen::Vector2d s = loop.tip_uv();
  const double e0 = std::hypot(60.0, 40.0);
  loop.step(true, s.x() + 60.0, s.y() - 40.0, 0.0, 0.0);
  const auto& c = w.config;
  const double left = c.grasp.timeout_s - c.frame_period_s * 0.0 - c.downward_closing_s;
  const double k =
      std::clamp(std::log(e0 / c.grasp.on_target_px) / left, c.downward_k_min, c.downward_k_max);
  EXPECT_NEAR(loop.status.gain, k, 1e-9);
  EXPECT_LT(loop.status.gain, c.gain);  // slower than the default law: gentler at impact
}

TEST(ClosedLoop, UpwardCatchGoesToDone) {
  const World w = World::load([](ServoConfig& c) { c.strategy.fixed = Strategy::kUpward; });
  Loop loop(w);
  loop.set_grain_gap(0.010);
  const Eigen::Vector2d start = loop.tip_uv();
  double u = start.x() + 20.0, v = start.y() + 40.0, dv = -1800.0;
  const double decel = 9.81 * 4740.0;
  GraspState last = GraspState::kWait;
  for (int i = 0; i < 100 && last != GraspState::kDone && last != GraspState::kFailed; ++i) {
    loop.step(true, u, v, 0.0, dv);
    last = loop.status.grasp;
    if (loop.command.close) {
      EXPECT_EQ(loop.status.phase, 2);
    }
    v += dv * loop.dt();
    dv += decel * loop.dt();
  }
  EXPECT_EQ(last, GraspState::kDone) << loop.status.reason;
  EXPECT_TRUE(loop.command.close);
  EXPECT_EQ(loop.command.mode, CommandMode::kHold);
}

TEST(ClosedLoop, StaleFeaturesGiveZeroCommand) {
  const World w = World::load([](ServoConfig& c) { c.strategy.fixed = Strategy::kPlane; });
  Controller ctl(w.config, w.robot, w.camera, w.grip);
  const int n = w.robot.num_actuated();
  FeaturesIn f;
  f.frame_seq = 5;
  const std::uint64_t now = 5'000'000'000;
  f.exposure_ns = now - 1'000'000;
  f.target = {true, 900.0, 500.0, 0.0, 0.0};
  f.tip = {true, 640.0, 520.0, 0.0, 0.0};
  JointStateIn js;
  js.count = n;
  js.stamp_ns = now;
  js.grip_opening = w.grip.spring.max_opening();
  CommandOut cmd;
  StatusOut st;
  ASSERT_EQ(ctl.step(f, js, now, cmd, st), StepResult::kOk);
  ASSERT_EQ(cmd.mode, CommandMode::kVelocity);
  double moving = 0.0;
  for (int i = 0; i < n; ++i) moving += std::abs(cmd.qdot_d[static_cast<std::size_t>(i)]);
  ASSERT_GT(moving, 0.0);

  // The same frame again.
  EXPECT_EQ(ctl.step(f, js, now + 2'000'000, cmd, st), StepResult::kStaleFeatures);
  EXPECT_EQ(cmd.mode, CommandMode::kHold);
  for (int i = 0; i < n; ++i) EXPECT_EQ(cmd.qdot_d[static_cast<std::size_t>(i)], 0.0);
  EXPECT_EQ(st.stale_features, 1u);
  // A new frame, but exposed too long ago.
  f.frame_seq = 6;
  EXPECT_EQ(ctl.step(f, js, now + 20'000'000, cmd, st), StepResult::kStaleFeatures);
  EXPECT_EQ(cmd.mode, CommandMode::kHold);
  EXPECT_EQ(st.stale_features, 2u);
  // No features at all within the deadline.
  ctl.missed_deadline(cmd, st);
  EXPECT_EQ(cmd.mode, CommandMode::kHold);
  EXPECT_EQ(st.stale_features, 3u);
  // Wrong joint count is refused, not indexed.
  f.frame_seq = 7;
  f.exposure_ns = now;
  js.count = n - 1;
  EXPECT_EQ(ctl.step(f, js, now + 1'000'000, cmd, st), StepResult::kBadInput);
  EXPECT_EQ(cmd.mode, CommandMode::kHold);
}

TEST(ClosedLoop, OnlyTaskJointsMove) {
  const World w = World::load(upward_no_close);
  Loop loop(w);
  const Eigen::Vector2d s = loop.tip_uv();
  for (int i = 0; i < 20; ++i) loop.step(true, s.x() + 40.0, s.y() + 30.0, 0.0, 0.0);
  const JointVec& wts = loop.controller().task_weights();
  for (int i = 0; i < w.robot.num_actuated(); ++i) {
    if (wts(i) == 0.0) {
      EXPECT_EQ(loop.q()(i), 0.0) << w.robot.actuated_joint_names()[static_cast<std::size_t>(i)];
    }
  }
  EXPECT_GT(loop.q().norm(), 0.0);
}

TEST(ClosedLoop, TrialResetStartsOver) {
  const World w = World::load([](ServoConfig& c) { c.grasp.timeout_s = 0.02; });
  Loop loop(w);
  const Eigen::Vector2d s = loop.tip_uv();
  for (int i = 0; i < 20; ++i) loop.step(true, s.x() + 200.0, s.y(), 0.0, 0.0);
  EXPECT_EQ(loop.status.grasp, GraspState::kFailed);
  EXPECT_STREQ(loop.status.reason, "timeout");
  loop.controller().reset(42);
  EXPECT_EQ(loop.controller().trial_id(), 42u);
  loop.step(true, s.x() + 200.0, s.y(), 0.0, 0.0);
  EXPECT_NE(loop.status.grasp, GraspState::kFailed);
}

}  // namespace
}  // namespace tweezers::servo
