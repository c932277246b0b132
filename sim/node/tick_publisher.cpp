#include "sim/node/tick_publisher.hpp"

#include <span>

#include "common/clock.hpp"
#include "runtime/role.hpp"
#include "runtime/trace_history.hpp"

namespace tweezers::sim {

namespace rt = runtime;

TickPublisher::TickPublisher(rt::Node& node)
    : frames_(node.make_writer<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames)),
      states_(
          node.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState)),
      truth_(node.make_writer<msgs::GroundTruthPubSubType>(
          rt::topics::kGroundTruth, rt::Role::kStatus, {.depth = rt::kTrialHistoryDepth})),
      loan_failures_(node.counter("sim.frame_loan_failures")),
      frames_published_(node.counter("sim.frames_published")) {}

void TickPublisher::send(const Tick& t, sim_render::Renderer& renderer, std::uint32_t exposure_us) {
  states_.write(t.state);
  if (t.kind == FrameKind::kStateOnly) return;
  const std::uint64_t exposure = t.exposure_ns != 0 ? t.exposure_ns : common::monotonic_ns();
  msgs::Frame* frame = frames_.loan();
  if (frame == nullptr) {
    loan_failures_.add();
  } else {
    renderer.render(t.scene, std::span<std::uint8_t>(frame->data().data(), frame->data().size()));
    frame->width(static_cast<std::uint16_t>(t.scene.roi.width));
    frame->height(static_cast<std::uint16_t>(t.scene.roi.height));
    frame->roi_x(static_cast<std::uint16_t>(t.scene.roi.x));
    frame->roi_y(static_cast<std::uint16_t>(t.scene.roi.y));
    frame->sensor_width(static_cast<std::uint16_t>(renderer.sensor().width));
    frame->sensor_height(static_cast<std::uint16_t>(renderer.sensor().height));
    frame->exposure_us(exposure_us);
    frame->trial_id(t.trial_id);
    frame->trace() = msgs::Trace{};
    frame->trace().frame_seq(t.seq);
    frame->trace().exposure_ns(exposure);
    frame->trace().frame_pub_ns(common::monotonic_ns());
    frames_.publish_loan(frame);
    frames_published_.add();
  }
  if (t.kind == FrameKind::kTrial) truth_.write(t.truth);
}

}  // namespace tweezers::sim
