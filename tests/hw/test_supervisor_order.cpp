// Command order across servo incarnations, and the samples that must not lock the bridge
// (hw/PROTOCOL.md, "Command order"). Each test fails on a supervisor that enforces seq
// order for its whole life or adds the age to the stamp.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "hw/safety/supervisor.hpp"
#include "tests/hw/supervisor_fixture.hpp"

using namespace tweezers::hw::safety::testing;

namespace {

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

s::CommandInput from(std::uint64_t incarnation, std::uint64_t seq, std::uint64_t stamp, double v) {
  s::CommandInput c = velocity(seq, stamp, v);
  c.incarnation = incarnation;
  return c;
}

// Runs incarnation `inc` for n periods from seq 1, one command a period.
void run_servo(Fixture& f, std::uint64_t inc, int n, double v) {
  for (int i = 1; i <= n; ++i) {
    ASSERT_EQ(f.sup.submit(from(inc, static_cast<std::uint64_t>(i), f.t, v), f.t),
              s::Event::kAccepted);
    ASSERT_EQ(f.step().cmd.mode, p::ControlMode::kVelocity);
  }
}

}  // namespace

TEST(SupervisorOrder, RestartedServoIsFollowedFromItsFirstCommand) {
  Fixture f;
  run_servo(f, 0x1111, 200, 0.5);
  // The servo dies: the deadline holds the hand.
  for (int i = 0; i < 15; ++i) f.step();
  ASSERT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  // Its successor starts again at seq 1 under a new incarnation.
  EXPECT_EQ(f.sup.submit(from(0x2222, 1, f.t, 0.25), f.t), s::Event::kAccepted);
  const s::TickOutput out = f.step();
  EXPECT_EQ(out.cmd.mode, p::ControlMode::kVelocity);
  EXPECT_DOUBLE_EQ(out.cmd.qdot_d[0], 0.25);
  EXPECT_EQ(f.sup.counters().get(s::Event::kNewIncarnation), 1U);
  EXPECT_EQ(f.sup.counters().get(s::Event::kIgnoredOutOfOrder), 0U);
  // Within the new incarnation, order holds again.
  ASSERT_EQ(f.sup.submit(from(0x2222, 2, f.t, 0.25), f.t), s::Event::kAccepted);
  EXPECT_EQ(f.sup.submit(from(0x2222, 2, f.t, 0.3), f.t), s::Event::kIgnoredOutOfOrder);
  EXPECT_EQ(f.sup.submit(from(0x2222, 1, f.t, 0.3), f.t), s::Event::kIgnoredOutOfOrder);
}

TEST(SupervisorOrder, ANewIncarnationWhileTheOldOneIsLiveHoldsOnePeriodFirst) {
  Fixture f;
  run_servo(f, 0x1111, 5, 0.5);
  ASSERT_EQ(f.sup.submit(from(0x2222, 1, f.t, -0.5), f.t), s::Event::kAccepted);
  const s::TickOutput first = f.step();
  EXPECT_EQ(first.cmd.mode, p::ControlMode::kHold);
  EXPECT_DOUBLE_EQ(first.cmd.qdot_d[0], 0.0);
  const s::TickOutput second = f.step();
  EXPECT_EQ(second.cmd.mode, p::ControlMode::kVelocity);
  EXPECT_DOUBLE_EQ(second.cmd.qdot_d[0], -0.5);
  EXPECT_EQ(f.sup.counters().get(s::Event::kNewIncarnation), 1U);
}

TEST(SupervisorOrder, ASampleWithTheLargestSeqLocksOutItsWriterForOneDeadlineAtMost) {
  Fixture f;
  run_servo(f, 0x1111, 5, 0.5);
  // Forged: the servo's own incarnation and seq 2^64-1.
  ASSERT_EQ(f.sup.submit(from(0x1111, kMax, f.t, 0.0), f.t), s::Event::kAccepted);
  const std::uint64_t forged_at = f.t;
  std::uint64_t seq = 6;
  std::uint64_t moving_again_at = 0;
  for (int i = 0; i < 100 && moving_again_at == 0; ++i) {
    f.sup.submit(from(0x1111, seq++, f.t, 0.5), f.t);
    const s::TickOutput out = f.step();
    if (out.cmd.mode == p::ControlMode::kVelocity && out.cmd.qdot_d[0] == 0.5) {
      moving_again_at = f.t;
    }
  }
  ASSERT_NE(moving_again_at, 0U) << "the forged sample locked the bridge";
  // Ignored while the forged command was live, then the deadline held, then the servo's
  // next command re-anchored the sequence.
  EXPECT_LE(moving_again_at - forged_at, config().command_deadline_ns + 2 * kMs);
  EXPECT_GE(f.sup.counters().get(s::Event::kIgnoredOutOfOrder), 1U);
  EXPECT_EQ(f.sup.counters().get(s::Event::kSeqResync), 1U);
  EXPECT_EQ(f.sup.counters().get(s::Event::kDeadlineHold), 1U);
}

TEST(SupervisorOrder, AForgedIncarnationCostsOneHoldPeriod) {
  Fixture f;
  run_servo(f, 0x1111, 5, 0.5);
  ASSERT_EQ(f.sup.submit(from(0x9999, kMax, f.t, 0.0), f.t), s::Event::kAccepted);
  f.step();
  // The real servo's next command is a new incarnation again: one hold, then followed.
  ASSERT_EQ(f.sup.submit(from(0x1111, 6, f.t, 0.5), f.t), s::Event::kAccepted);
  EXPECT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  EXPECT_DOUBLE_EQ(f.step().cmd.qdot_d[0], 0.5);
  EXPECT_EQ(f.sup.counters().get(s::Event::kNewIncarnation), 2U);
}

TEST(SupervisorOrder, TheLargestStampIsCountedAsFutureAndChangesNothing) {
  Fixture f;
  run_servo(f, 0x1111, 5, 0.5);
  EXPECT_EQ(f.sup.submit(from(0x1111, 6, kMax, 0.0), f.t), s::Event::kIgnoredFuture);
  EXPECT_EQ(f.sup.submit(from(0x1111, kMax, kMax - 10 * kMs, 0.0), f.t), s::Event::kIgnoredFuture);
  EXPECT_EQ(f.sup.counters().get(s::Event::kIgnoredStale), 0U);
  // The ordinary next command still goes through.
  EXPECT_EQ(f.sup.submit(from(0x1111, 6, f.t, 0.25), f.t), s::Event::kAccepted);
  EXPECT_DOUBLE_EQ(f.step().cmd.qdot_d[0], 0.25);
}

TEST(SupervisorOrder, AFreshStampAtTheToleranceIsAcceptedAndOnePastItIsFuture) {
  Fixture f;
  const std::uint64_t tol = config().future_tolerance_ns;
  EXPECT_EQ(f.sup.submit(from(1, 1, f.t + tol + 1, 0.1), f.t), s::Event::kIgnoredFuture);
  EXPECT_EQ(f.sup.submit(from(1, 2, f.t + tol, 0.1), f.t), s::Event::kAccepted);
  const std::uint64_t age = config().max_command_age_ns;
  EXPECT_EQ(f.sup.submit(from(1, 3, f.t - age - 1, 0.1), f.t), s::Event::kIgnoredStale);
}

TEST(SupervisorOrder, ALateDuplicateAfterTheDeadlineDoesNotRestartMotion) {
  Fixture f;
  const std::uint64_t sent = f.t;
  ASSERT_EQ(f.sup.submit(from(0x1111, 7, sent, 0.5), f.t), s::Event::kAccepted);
  for (int i = 0; i < 12; ++i) f.step();
  ASSERT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
  // The same sample again, still within the max age: not newer by stamp, so not a resync.
  EXPECT_EQ(f.sup.submit(from(0x1111, 7, sent, 0.5), f.t), s::Event::kIgnoredOutOfOrder);
  EXPECT_EQ(f.step().cmd.mode, p::ControlMode::kHold);
}
