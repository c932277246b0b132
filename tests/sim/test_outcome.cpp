#include <gtest/gtest.h>

#include "sim/world/outcome.hpp"

namespace tweezers::sim {
namespace {

StepEvents at(double t) {
  StepEvents e;
  e.t = t;
  e.target_visible = true;
  return e;
}

TEST(Judge, HeldForTheHoldTimeIsGrasped) {
  TrialJudge j({.window_s = 0.2, .hold_s = 0.1});
  double t = 0.0;
  for (; t < 0.05; t += 0.001) EXPECT_EQ(j.update(at(t)), Outcome::kRunning);
  const double start = t;
  for (; t < start + 0.0995; t += 0.001) {
    auto e = at(t);
    e.held = true;
    EXPECT_EQ(j.update(e), Outcome::kRunning);
  }
  auto e = at(start + 0.1);
  e.held = true;
  EXPECT_EQ(j.update(e), Outcome::kGrasped);
  EXPECT_DOUBLE_EQ(j.first_visible_time(), 0.0);
  EXPECT_DOUBLE_EQ(j.outcome_time(), start + 0.1);
}

TEST(Judge, AHoldInterruptedRestartsItsClock) {
  TrialJudge j({.window_s = 1.0, .hold_s = 0.1});
  auto e = at(0.0);
  e.held = true;
  j.update(e);
  j.update(at(0.05));  // not held for one step, nor released from a hold: a bobble
  e.t = 0.11;
  EXPECT_EQ(j.update(e), Outcome::kRunning);
  EXPECT_DOUBLE_EQ(j.held_since(), 0.11);
}

TEST(Judge, GraspThatStartedInsideTheWindowMayFinishAfterIt) {
  TrialJudge j({.window_s = 0.2, .hold_s = 0.1});
  j.update(at(0.0));
  for (double t = 0.15; t < 0.2505; t += 0.001) {
    auto e = at(t);
    e.held = true;
    j.update(e);
  }
  EXPECT_EQ(j.outcome(), Outcome::kGrasped);
}

TEST(Judge, NotGraspedWithinTheWindowOfFirstSightIsTimeout) {
  TrialJudge j({.window_s = 0.2, .hold_s = 0.1});
  StepEvents hidden;
  hidden.t = 0.0;
  EXPECT_EQ(j.update(hidden), Outcome::kRunning);
  hidden.t = 0.5;  // the clock only starts once the target has been seen
  EXPECT_EQ(j.update(hidden), Outcome::kRunning);
  j.update(at(0.6));
  EXPECT_EQ(j.update(at(0.8)), Outcome::kRunning);
  EXPECT_EQ(j.update(at(0.8001)), Outcome::kTimeout);
}

TEST(Judge, EventsMapToTheirOutcomes) {
  struct Case {
    void (*set)(StepEvents&);
    Outcome want;
  };
  const Case cases[] = {
      {[](StepEvents& e) { e.flipped = true; }, Outcome::kFlipped},
      {[](StepEvents& e) { e.closed_empty = true; }, Outcome::kMissed},
      {[](StepEvents& e) { e.out_of_reach = true; }, Outcome::kMissed},
      {[](StepEvents& e) { e.servo_failed = true; }, Outcome::kLost},
  };
  for (const auto& c : cases) {
    TrialJudge j({});
    auto e = at(0.01);
    c.set(e);
    EXPECT_EQ(j.update(e), c.want);
    // Decided once: later events do not change it.
    auto later = at(0.02);
    later.held = true;
    EXPECT_EQ(j.update(later), c.want);
  }
}

TEST(Judge, ReleaseAfterAHoldIsDropped) {
  TrialJudge j({});
  auto e = at(0.0);
  e.held = true;
  j.update(e);
  auto r = at(0.03);
  r.released = true;
  EXPECT_EQ(j.update(r), Outcome::kDropped);
}

TEST(Judge, FlipWinsOverTheServoGivingUpInTheSameStep) {
  TrialJudge j({});
  auto e = at(0.01);
  e.flipped = true;
  e.servo_failed = true;
  EXPECT_EQ(j.update(e), Outcome::kFlipped);
}

TEST(Judge, NamesAreStable) {
  EXPECT_EQ(outcome_name(Outcome::kGrasped), "grasped");
  EXPECT_EQ(outcome_name(Outcome::kFlipped), "flipped");
  EXPECT_EQ(outcome_name(Outcome::kTimeout), "timeout");
}

}  // namespace
}  // namespace tweezers::sim
