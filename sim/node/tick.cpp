#include "sim/node/tick.hpp"

#include <cmath>
#include <optional>

#include "common/clock.hpp"
#include "sim/node/frame_scene.hpp"
#include "sim/node/messages.hpp"

namespace tweezers::sim {

Tick TickBuilder::snapshot(FrameKind kind, const World& world, const Trial& trial) {
  Tick t;
  t.kind = kind;
  t.trial_id = trial.id;
  if (kind != FrameKind::kStateOnly) {
    const bool repeat = kind == FrameKind::kRepeat;
    t.seq = repeat ? frame_seq_ : ++frame_seq_;
    // Lockstep runs on the image clock: stamps advance by exactly one frame period per
    // frame, across trials, whatever the pipeline's pace, so the tracker's velocities and
    // the servo's timing see the same numbers in every run of a seed. Real time stamps
    // the wall clock when the frame is sent.
    if (lockstep_) {
      if (!repeat) clock_.expose(static_cast<std::uint64_t>(std::llround(1e9 / trial.fps)));
      t.exposure_ns = clock_.last_exposure_ns();
    }
    // The sensor noise is picked by the frame's number within its trial, not by its
    // sequence number: that counts every frame the node has sent, so a trial's images
    // (and all that follows from them) would depend on the trials run before it.
    t.scene = make_scene(world, t.seq - trial.first_seq);
    if (kind == FrameKind::kIdle) t.scene.disc.enabled = false;
    if (kind == FrameKind::kTrial) {
      fill_ground_truth(world.truth(), trial.id, trial.seed, t.seq, std::nullopt, t.truth);
    }
  }
  fill_state(world, t.state);
  return t;
}

msgs::GroundTruth TickBuilder::final_truth(const World& world, const Trial& trial) const {
  const bool undecided = world.truth().outcome == Outcome::kRunning;
  msgs::GroundTruth g;
  fill_ground_truth(world.truth(), trial.id, trial.seed, frame_seq_,
                    undecided ? std::optional(msgs::OUTCOME_TIMEOUT) : std::nullopt, g);
  return g;
}

void TickBuilder::fill_state(const World& world, msgs::JointState& s) {
  s.last_applied(last_applied_);
  s.seq(++state_seq_);
  // On the image clock in lockstep: the state belongs to the frame just published.
  s.stamp_ns(lockstep_ ? clock_.last_exposure_ns() : common::monotonic_ns());
  fill_joint_state(world, robot_, s);
}

}  // namespace tweezers::sim
