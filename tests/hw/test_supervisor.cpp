// Each safety rule of the bridge on plain data: every test fails if its rule is removed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "hw/safety/supervisor.hpp"

#include "tests/hw/supervisor_fixture.hpp"

using namespace tweezers::hw::safety::testing;

TEST(Supervisor, ForwardsAValidCommand) {
  Fixture f;
  ASSERT_EQ(f.sup.lifecycle(), s::Lifecycle::kActive);
  EXPECT_EQ(f.sup.submit(velocity(1, f.t, 0.5), f.t), s::Event::kAccepted);
  const s::TickOutput out = f.step();
  EXPECT_TRUE(out.send);
  EXPECT_EQ(out.cmd.mode, p::ControlMode::kVelocity);
  EXPECT_EQ(out.source_seq, 1U);
  EXPECT_DOUBLE_EQ(out.cmd.qdot_d[2], 0.5);
  EXPECT_EQ(out.cmd.count, 3);
  EXPECT_EQ(out.cmd.model_hash, kHash);
  EXPECT_FALSE(f.sup.holding());
}

TEST(Supervisor, RejectsNonFinite) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Fixture f;
    s::CommandInput c = velocity(1, f.t, 0.5);
    c.qdot_d[1] = bad;
    EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedNonFinite);
    c = velocity(2, f.t, 0.5);
    c.grip_force = bad;
    EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedNonFinite);
    c = velocity(3, f.t, 0.5);
    c.q_d[0] = bad;  // even an unused target must be a number
    EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedNonFinite);
    EXPECT_EQ(f.sup.counters().get(s::Event::kRejectedNonFinite), 3U);
    EXPECT_TRUE(f.step().cmd.mode == p::ControlMode::kHold);
  }
}

TEST(Supervisor, RejectsOutOfRange) {
  Fixture f;
  EXPECT_EQ(f.sup.submit(velocity(1, f.t, 4.5), f.t), s::Event::kRejectedRange);  // > 2 x 2 rad/s
  s::CommandInput c = velocity(2, f.t, 0.1);
  c.grip_force = -0.1;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedRange);
  c.grip_force = 5.1;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedRange);
  c = velocity(3, f.t, 0.0);
  c.mode = 2;
  c.q_d = {0.0, 1.2, 0.0};  // beyond the limit by more than the 0.1 margin
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedRange);
  c.mode = 7;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedMode);
  EXPECT_EQ(f.sup.counters().get(s::Event::kRejectedRange), 4U);
  EXPECT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
}

TEST(Supervisor, RejectsWrongCountAndModelHash) {
  Fixture f;
  s::CommandInput c = velocity(1, f.t, 0.1);
  c.count = 2;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedCount);
  c.count = 17;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedCount);
  c = velocity(1, f.t, 0.1);
  c.model_hash = kHash + 1;
  EXPECT_EQ(f.sup.submit(c, f.t), s::Event::kRejectedModelHash);
  p::StateDatagram st = state();
  st.model_hash = 1;
  EXPECT_FALSE(f.sup.on_state(st, f.t));
  EXPECT_EQ(f.sup.counters().get(s::Event::kStateRejected), 1U);
}

TEST(Supervisor, ClampsVelocity) {
  Fixture f;
  ASSERT_EQ(f.sup.submit(velocity(1, f.t, 3.0), f.t),
            s::Event::kAccepted);  // limit 2, reject above 4
  const s::TickOutput out = f.step();
  EXPECT_DOUBLE_EQ(out.cmd.qdot_d[0], 2.0);
  EXPECT_EQ(f.sup.counters().get(s::Event::kClampedVelocity), 1U);
}

TEST(Supervisor, ClampsAcceleration) {
  Fixture f(limits(100.0));  // 0.1 rad/s per 1 ms period
  ASSERT_EQ(f.sup.submit(velocity(1, f.t, 1.0), f.t), s::Event::kAccepted);
  EXPECT_NEAR(f.step().cmd.qdot_d[0], 0.1, 1e-12);
  EXPECT_NEAR(f.step().cmd.qdot_d[0], 0.2, 1e-12);
  EXPECT_NEAR(f.step().cmd.qdot_d[0], 0.3, 1e-12);
  EXPECT_EQ(f.sup.counters().get(s::Event::kClampedAcceleration), 3U);
}

TEST(Supervisor, KeepsJointsInsideTheirRange) {
  Fixture f;
  ASSERT_EQ(f.sup.submit(velocity(1, f.t, 1.5), f.t), s::Event::kAccepted);
  const s::TickOutput out = f.step(0.999);    // 1 mm/rad below the upper limit
  EXPECT_NEAR(out.cmd.qdot_d[0], 1.0, 1e-9);  // (1.0 - 0.999) / 1 ms
  EXPECT_LE(out.cmd.q_d[0], 1.0);
  EXPECT_EQ(f.sup.counters().get(s::Event::kClampedPosition), 1U);
  const s::TickOutput at_limit = f.step(1.0);
  EXPECT_NEAR(at_limit.cmd.qdot_d[0], 0.0, 1e-12);
}

TEST(Supervisor, PositionModeIsRateLimitedAndClamped) {
  Fixture f;
  s::CommandInput c = velocity(1, f.t, 0.0);
  c.mode = 2;
  c.q_d = {1.05, -0.5, 0.0};  // joint a beyond its limit, within the reject margin
  ASSERT_EQ(f.sup.submit(c, f.t), s::Event::kAccepted);
  double last = 0.0;
  for (int i = 0; i < 600; ++i) {
    const s::TickOutput out = f.step();
    ASSERT_EQ(out.cmd.mode, p::ControlMode::kPosition);
    ASSERT_LE(out.cmd.q_d[0], 1.0);
    ASSERT_LE(out.cmd.q_d[0] - last, 2.0 * 1e-3 + 1e-12);  // never faster than 2 rad/s
    last = out.cmd.q_d[0];
    if (i % 5 == 0)
      f.sup.submit(
          [&] {
            auto k = c;
            k.seq = 2 + static_cast<std::uint64_t>(i);
            k.stamp_ns = f.t;
            return k;
          }(),
          f.t);
  }
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_GE(f.sup.counters().get(s::Event::kClampedPosition), 1U);
}

TEST(Supervisor, IgnoresStaleFutureAndOutOfOrder) {
  Fixture f;
  EXPECT_EQ(f.sup.submit(velocity(1, f.t - 51 * kMs, 0.5), f.t), s::Event::kIgnoredStale);
  EXPECT_EQ(f.sup.submit(velocity(2, f.t + 6 * kMs, 0.5), f.t), s::Event::kIgnoredFuture);
  EXPECT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  EXPECT_EQ(f.sup.submit(velocity(5, f.t - 49 * kMs, 0.5), f.t), s::Event::kAccepted);
  EXPECT_EQ(f.sup.submit(velocity(5, f.t, 0.7), f.t), s::Event::kIgnoredOutOfOrder);
  EXPECT_EQ(f.sup.submit(velocity(4, f.t, 0.7), f.t), s::Event::kIgnoredOutOfOrder);
  EXPECT_DOUBLE_EQ(f.step().cmd.qdot_d[0], 0.5);
}

TEST(Supervisor, HoldsWithinOnePeriodOfAMissedDeadline) {
  Fixture f;
  const std::uint64_t rx = f.t;
  ASSERT_EQ(f.sup.submit(velocity(1, rx, 0.5), rx), s::Event::kAccepted);
  while (f.t + kMs <= rx + 10 * kMs) {
    ASSERT_DOUBLE_EQ(f.step().cmd.qdot_d[0], 0.5) << (f.t - rx) / kMs << " ms";
  }
  // The first tick past the 10 ms deadline holds.
  const s::TickOutput held = f.step();
  EXPECT_EQ(held.cmd.mode, p::ControlMode::kHold);
  EXPECT_DOUBLE_EQ(held.cmd.qdot_d[0], 0.0);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  EXPECT_EQ(f.sup.counters().get(s::Event::kDeadlineHold), 1U);  // one miss, one count
  ASSERT_EQ(f.sup.submit(velocity(2, f.t, 0.25), f.t), s::Event::kAccepted);
  EXPECT_DOUBLE_EQ(f.step().cmd.qdot_d[0], 0.25);
}

TEST(Supervisor, EstopLatchesUntilRearmAndAFreshCommand) {
  Fixture f;
  ASSERT_EQ(f.sup.submit(velocity(1, f.t, 0.5), f.t), s::Event::kAccepted);
  f.sup.engage_estop();
  s::TickOutput out = f.step();
  EXPECT_EQ(out.cmd.mode, p::ControlMode::kHold);
  EXPECT_NE(out.cmd.flags & p::kFlagEstop, 0);
  EXPECT_EQ(f.sup.submit(velocity(2, f.t, 0.5), f.t), s::Event::kIgnoredEstop);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  EXPECT_TRUE(f.sup.estop_latched());
  ASSERT_TRUE(f.sup.rearm());
  out = f.step();
  EXPECT_EQ(out.cmd.mode, p::ControlMode::kHold);  // the pre-estop command is gone
  EXPECT_EQ(out.cmd.flags & p::kFlagEstop, 0);
  ASSERT_EQ(f.sup.submit(velocity(3, f.t, 0.5), f.t), s::Event::kAccepted);
  EXPECT_EQ(f.step().cmd.mode, p::ControlMode::kVelocity);
  EXPECT_FALSE(f.sup.rearm());
  EXPECT_EQ(f.sup.counters().get(s::Event::kEstopEngaged), 1U);
  EXPECT_EQ(f.sup.counters().get(s::Event::kEstopRearmed), 1U);
}

TEST(Supervisor, EstopKeepsTheGrip) {
  Fixture f;
  s::CommandInput c = velocity(1, f.t, 0.5);
  c.close = true;
  c.grip_force = 2.0;
  ASSERT_EQ(f.sup.submit(c, f.t), s::Event::kAccepted);
  f.step();
  f.sup.engage_estop();
  const s::TickOutput out = f.step();
  EXPECT_NE(out.cmd.flags & p::kFlagClose, 0);
  EXPECT_DOUBLE_EQ(out.cmd.grip_force, 2.0);
}

TEST(Supervisor, SilentControllerIsAFaultProbedWithBackoff) {
  Fixture f;
  ASSERT_EQ(f.sup.submit(velocity(1, f.t, 0.5), f.t), s::Event::kAccepted);
  const std::uint64_t last_reply = f.t;
  int sends = 0;
  std::uint64_t previous_send = 0;
  std::uint64_t last_gap = 0;
  for (int i = 0; i < 1000; ++i) {  // 1 s of ticks with no state at all
    f.t += kMs;
    const s::TickOutput out = f.sup.tick(f.t);
    if (f.t > last_reply + 20 * kMs) {
      ASSERT_EQ(f.sup.lifecycle(), s::Lifecycle::kFault);
      ASSERT_EQ(out.cmd.mode, p::ControlMode::kHold);
      if (out.send) {
        ++sends;
        if (previous_send != 0) {
          const std::uint64_t gap = f.t - previous_send;
          EXPECT_GE(gap, last_gap);  // intervals never shrink
          last_gap = gap;
        }
        previous_send = f.t;
      }
    }
  }
  EXPECT_EQ(f.sup.counters().get(s::Event::kControllerSilent), 1U);
  // 10, 20, 40, 80, 160, 160, ... ms: 9 probes in ~980 ms, not 980 datagrams.
  EXPECT_GE(sends, 5);
  EXPECT_LE(sends, 12);
  EXPECT_EQ(last_gap, 160 * kMs);
  // Back: configured, then (auto) active; the old command is past its deadline.
  f.sup.on_state(state(), f.t);
  EXPECT_EQ(f.sup.lifecycle(), s::Lifecycle::kConfigured);
  EXPECT_EQ(f.sup.counters().get(s::Event::kControllerRecovered), 1U);
  EXPECT_EQ(f.sup.tick(f.t).cmd.mode, p::ControlMode::kHold);
  EXPECT_EQ(f.sup.lifecycle(), s::Lifecycle::kActive);
}

TEST(Supervisor, ConfiguredBeforeActive) {
  s::SafetyConfig c = config();
  c.auto_activate = false;
  s::Supervisor sup(limits(), c);
  std::uint64_t t = 1000 * kMs;
  EXPECT_EQ(sup.lifecycle(), s::Lifecycle::kUnconfigured);
  EXPECT_FALSE(sup.activate());  // no state read yet
  ASSERT_EQ(sup.submit(velocity(1, t, 0.5), t), s::Event::kAccepted);
  EXPECT_EQ(sup.tick(t).cmd.mode, p::ControlMode::kHold);
  sup.on_state(state(), t);
  EXPECT_EQ(sup.lifecycle(), s::Lifecycle::kConfigured);
  t += kMs;
  EXPECT_EQ(sup.tick(t).cmd.mode, p::ControlMode::kHold);  // configured: reads, does not move
  ASSERT_TRUE(sup.activate());
  t += kMs;
  sup.on_state(state(), t);
  EXPECT_EQ(sup.tick(t).cmd.mode, p::ControlMode::kVelocity);
}

TEST(Supervisor, RefusesBadLimitsAndConfig) {
  s::Limits l = limits();
  l.joints[1].lower = 2.0;
  EXPECT_THROW(s::Supervisor(l, config()), std::invalid_argument);
  l = limits();
  l.joints[0].velocity = 0.0;
  EXPECT_THROW(s::Supervisor(l, config()), std::invalid_argument);
  l = limits();
  l.joints.clear();
  EXPECT_THROW(s::Supervisor(l, config()), std::invalid_argument);
  s::SafetyConfig c = config();
  c.command_deadline_ns = 0;
  EXPECT_THROW(s::Supervisor(limits(), c), std::invalid_argument);
  c = config();
  c.retry_max_ns = 1;
  EXPECT_THROW(s::Supervisor(limits(), c), std::invalid_argument);
}
