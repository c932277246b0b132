#pragma once
// Writes a tick (sim/node/tick.hpp) to the sim's topics: hand/joint_state,
// camera/frame (rendered into a loan) and sim/ground_truth.
#include <cstdint>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "sim/node/tick.hpp"
#include "sim/render/renderer.hpp"

namespace tweezers::sim {

class TickPublisher {
 public:
  explicit TickPublisher(runtime::Node& node);

  // The joint state first (in lockstep stamped with the frame's exposure), so the servo's
  // reader wakes while the frame renders, not beside the tracker once the frame is out (on
  // two cores it would take the CPU the tracker is woken for, and delay the frame's
  // delivery to it); then the frame; then the ground truth. No lock needed: the caller's
  // thread alone changes the renderer.
  void send(const Tick& t, sim_render::Renderer& renderer, std::uint32_t exposure_us);
  void write_truth(const msgs::GroundTruth& g) { truth_.write(g); }
  int frame_readers() const noexcept { return frames_.matched(); }

 private:
  runtime::Writer<msgs::FramePubSubType> frames_;
  runtime::Writer<msgs::JointStatePubSubType> states_;
  runtime::Writer<msgs::GroundTruthPubSubType> truth_;
  runtime::NamedCounter& loan_failures_;
  runtime::NamedCounter& frames_published_;
};

}  // namespace tweezers::sim
