#pragma once
// What one tick of the sim's camera sends, taken from the world under the state lock: a
// frame's scene, its joint state and ground truth. Rendering and writing it need no lock
// (TickPublisher::send), so in real time a command arriving meanwhile applies at once
// instead of waiting behind a render or a write. Plain data, no DDS.
#include <cstdint>

#include "model/robot_model.hpp"
#include "msgs/tweezers.h"
#include "runtime/lockstep_clock.hpp"
#include "sim/node/trial_sequencer.hpp"
#include "sim/render/renderer.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

// kTrial: a trial's frame. kRepeat: the same frame again (same seq and stamps), when the
// first copy went unanswered. kIdle: the camera between trials: the world held still, no
// grain in view, no ground truth. kStateOnly: the joint-state tick between frames.
enum class FrameKind { kTrial, kRepeat, kIdle, kStateOnly };

struct Tick {
  FrameKind kind = FrameKind::kTrial;
  std::uint64_t seq = 0;
  std::uint64_t exposure_ns = 0;  // lockstep: the image clock's; 0: stamped when sent
  std::uint64_t trial_id = 0;
  msgs::JointState state;
  sim_render::Scene scene;
  msgs::GroundTruth truth;
};

class TickBuilder {
 public:
  // lockstep: frames and joint states on clock's image clock; else stamped when taken/sent.
  TickBuilder(const model::RobotModel& robot, runtime::LockstepClock& clock, bool lockstep)
      : robot_(robot), clock_(clock), lockstep_(lockstep) {}

  Tick snapshot(FrameKind kind, const World& world, const Trial& trial);
  // The trial's last ground truth: its outcome, or timeout when the hard stop came first.
  msgs::GroundTruth final_truth(const World& world, const Trial& trial) const;

  std::uint64_t frame_seq() const noexcept { return frame_seq_; }
  // The last command applied (its trace, with applied_ns), carried by each joint state.
  msgs::Trace& last_applied() noexcept { return last_applied_; }
  const msgs::Trace& last_applied() const noexcept { return last_applied_; }

 private:
  void fill_state(const World& world, msgs::JointState& s);

  const model::RobotModel& robot_;
  runtime::LockstepClock& clock_;
  bool lockstep_;
  std::uint64_t frame_seq_ = 0;
  std::uint64_t state_seq_ = 0;
  msgs::Trace last_applied_;
};

}  // namespace tweezers::sim
