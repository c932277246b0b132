// What a sim tick sends (sim/node/tick.hpp): frame numbers, image-clock stamps, repeats,
// idle and state-only ticks, the final ground truth.
#include <gtest/gtest.h>

#include <cmath>

#include "common/log.hpp"
#include "runtime/lockstep_clock.hpp"
#include "sim/node/tick.hpp"
#include "sim/node/trial_sequencer.hpp"
#include "sim_node_fixture.hpp"

namespace tweezers::sim {
namespace {

struct TickFixture {
  testing::ShippedSim sim;
  common::Logger log{"tick-test", common::LogLevel::kOff};
  runtime::LockstepClock clock{{}, 1'000'000'000};
  TrialSequencer trials{sim.config, sim.world, 500.0, log};
  TickBuilder ticks{sim.robot, clock, true};
  std::uint64_t period_ns() const {
    return static_cast<std::uint64_t>(std::llround(1e9 / trials.trial().fps));
  }
};

TEST(SimTick, LockstepFramesAndTheirStatesAreOnTheImageClock) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(1, "plane_slide", 3), f.ticks.frame_seq()));
  const Tick a = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  const Tick b = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  EXPECT_EQ(a.seq, 1u);
  EXPECT_EQ(b.seq, 2u);
  EXPECT_EQ(a.exposure_ns, 1'000'000'000u);
  EXPECT_EQ(b.exposure_ns - a.exposure_ns, f.period_ns());
  EXPECT_EQ(b.state.stamp_ns(), b.exposure_ns) << "the state belongs to its frame";
  EXPECT_EQ(b.state.seq(), a.state.seq() + 1);
  EXPECT_EQ(b.trial_id, 1u);
  EXPECT_EQ(b.truth.frame_seq(), 2u);
  EXPECT_EQ(b.truth.trial_id(), 1u);
  EXPECT_TRUE(b.scene.disc.enabled);
}

TEST(SimTick, ARepeatKeepsItsFramesNumberAndStamp) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(1, "upward", 3), f.ticks.frame_seq()));
  const Tick a = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  const Tick r = f.ticks.snapshot(FrameKind::kRepeat, f.sim.world, f.trials.trial());
  EXPECT_EQ(r.seq, a.seq);
  EXPECT_EQ(r.exposure_ns, a.exposure_ns);
  EXPECT_EQ(r.state.stamp_ns(), a.state.stamp_ns());
  const Tick next = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  EXPECT_EQ(next.seq, a.seq + 1);
  EXPECT_EQ(next.exposure_ns, a.exposure_ns + f.period_ns());
}

TEST(SimTick, IdleAndStateOnlyTicks) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(1, "upward", 3), f.ticks.frame_seq()));
  const Tick idle = f.ticks.snapshot(FrameKind::kIdle, f.sim.world, f.trials.trial());
  EXPECT_FALSE(idle.scene.disc.enabled) << "no grain in view between trials";
  EXPECT_EQ(idle.truth.frame_seq(), 0u) << "no ground truth for an idle frame";
  const Tick state = f.ticks.snapshot(FrameKind::kStateOnly, f.sim.world, f.trials.trial());
  EXPECT_EQ(state.seq, 0u);
  EXPECT_EQ(f.ticks.frame_seq(), idle.seq) << "a state-only tick is no frame";
}

TEST(SimTick, ATrialsFramesAreNumberedFromItsStartForTheirNoise) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(1, "upward", 3), f.ticks.frame_seq()));
  const Tick first = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  // The same trial again after other frames: its first frame's scene is the same.
  ASSERT_TRUE(f.trials.start(testing::trial_start(2, "upward", 3), f.ticks.frame_seq()));
  const Tick again = f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  EXPECT_NE(again.seq, first.seq);
  EXPECT_EQ(again.scene.frame_seed, first.scene.frame_seed);
}

TEST(SimTick, TheFinalTruthSaysTimeoutWhenTheHardStopCameFirst) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(7, "upward", 3), f.ticks.frame_seq()));
  f.ticks.snapshot(FrameKind::kTrial, f.sim.world, f.trials.trial());
  const msgs::GroundTruth g = f.ticks.final_truth(f.sim.world, f.trials.trial());
  ASSERT_EQ(f.sim.world.truth().outcome, Outcome::kRunning);
  EXPECT_EQ(g.outcome(), msgs::OUTCOME_TIMEOUT);
  EXPECT_EQ(g.trial_id(), 7u);
  EXPECT_EQ(g.frame_seq(), f.ticks.frame_seq());
}

TEST(SimTick, EachStateCarriesTheLastCommandApplied) {
  TickFixture f;
  ASSERT_TRUE(f.trials.start(testing::trial_start(1, "upward", 3), f.ticks.frame_seq()));
  f.ticks.last_applied().frame_seq(12);
  f.ticks.last_applied().applied_ns(99);
  const Tick t = f.ticks.snapshot(FrameKind::kStateOnly, f.sim.world, f.trials.trial());
  EXPECT_EQ(t.state.last_applied().frame_seq(), 12u);
  EXPECT_EQ(t.state.last_applied().applied_ns(), 99u);
}

}  // namespace
}  // namespace tweezers::sim
