#include "services/tracker/node.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/lifecycle.hpp"
#include "runtime/lockstep_clock.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/role.hpp"
#include "services/tracker/frame_check.hpp"
#include "services/tracker/tracker.hpp"

namespace tweezers::tracker {
namespace {

namespace rt = runtime;

void fill_point(const FeatureEstimate& e, msgs::ImagePoint& p) {
  p.valid(e.valid);
  p.quality(static_cast<float>(e.quality));
  p.u(e.u);
  p.v(e.v);
  p.du(e.du);
  p.dv(e.dv);
  p.position_sd_px(static_cast<float>(e.sd_px));
}

// The frame's work runs in the thread that delivers it (on_frame), not in a node thread
// woken by it: the hop costs a context switch less. The host's thread only keeps the
// writer alive while no frames come and applies system/trial to a camera's frames.
class TrackerNode final : public rt::LifecycleNode {
  static constexpr std::uint64_t kIdleNs = 100'000'000;

 public:
  TrackerNode(const TrackerConfig& config, common::Logger& log) : log_(log), tracker_(config) {}

  void configure(rt::Node& node) override {
    node_ = &node;
    // The frame deadline is the runtime's, from --camera-rate: the same value the frame
    // writer offers, so DDS matches them (a fixed value here would be refused whenever
    // it is shorter than the writer's).
    frames_.emplace(node.make_reader<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames));
    features_.emplace(
        node.make_writer<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures));
    bad_frames_ = &node.counter("tracker.bad_frames");
    acquisitions_ = &node.counter("tracker.acquisitions");
    target_missing_ = &node.counter("tracker.target_missing");
    tip_missing_ = &node.counter("tracker.tip_missing");
    write_failures_ = &node.counter("tracker.write_failures");
    trial_resets_ = &node.counter("tracker.trial_resets");
    // Track restarts (a feature lost, or a jump no motion explains), from the tracker's
    // counts since its last reset.
    target_restarts_ = &node.counter("tracker.target_restarts");
    tip_restarts_ = &node.counter("tracker.tip_restarts");
  }

  void activate(rt::LifecycleHost& host) override {
    node_->start_diagnostics();
    last_frame_ns_ = common::monotonic_ns();
    log_.info("tracking camera/frame -> vision/features (domain %d)", node_->options().domain_id);
    host.answer<rt::Take::kLoaned>(
        *frames_, [this](const msgs::Frame& f, std::uint64_t received) { on_frame(f, received); });
  }

  // A trial's features must depend on its frames only, like the servo's state machine.
  // Frames that carry their trial (the simulator's) reset the tracker when it changes, in
  // frame order (on_frame); system/trial resets it only for frames that do not (a
  // camera's), since it may arrive after the trial's first frame and would make a seed's
  // run differ.
  void reset(const msgs::TrialControl& trial) override {
    if (trial.command() != msgs::TRIAL_START && trial.command() != msgs::TRIAL_STOP) return;
    if (clock_.following_a_trial()) return;
    restart_tracker();
    log_.info("trial %llu %s: tracker reset", static_cast<unsigned long long>(trial.trial_id()),
              trial.command() == msgs::TRIAL_START ? "start" : "stop");
  }

  std::uint64_t tick(runtime::StateLock&, std::uint64_t now_ns) override {
    // vision/features' liveliness is manual (config/qos/tweezers.xml): writes assert it,
    // and this does while no frames come, so an idle tracker is not reported lost.
    if (now_ns - last_frame_ns_ > kIdleNs) features_->assert_liveliness();
    return kIdleNs;
  }

  void deactivate() override { node_->publish_diagnostics(); }

 private:
  void restart_tracker() {
    tracker_.reset();
    seen_target_restarts_ = seen_tip_restarts_ = 0;
    trial_resets_->add();
  }

  static void count_restarts(rt::NamedCounter& c, std::uint64_t now, std::uint64_t& seen) {
    c.add(now >= seen ? now - seen : now);
    seen = now;
  }

  // A start that came before this frame has applied to it (the host takes system/trial
  // first): the sim sends a trial's first frame only after the servo has answered the
  // start, which the tracker heard too.
  void on_frame(const msgs::Frame& f, std::uint64_t received) {
    last_frame_ns_ = received;
    if (clock_.follow(f.trial_id())) restart_tracker();
    // The simulator resends a trial's first frame when no command answered it (a link
    // still matching): answered again, not measured again, so the filters step once per
    // frame whatever copy got through.
    if (clock_.is_repeat(f.trace().frame_seq())) {
      if (!features_->write(msg_)) write_failures_->add();
      return;
    }
    clock_.answered(f.trace().frame_seq());
    const FrameGeometry g{f.width(), f.height(),       f.roi_x(),
                          f.roi_y(), f.sensor_width(), f.sensor_height()};
    if (const char* why = check_frame_geometry(g, f.data().size())) {
      bad_frames_->add();
      log_.warn("frame %llu refused: %s", static_cast<unsigned long long>(f.trace().frame_seq()),
                why);
      return;
    }
    const ImageView view{f.data().data(), f.width(), f.height(), f.width(), f.roi_x(), f.roi_y()};
    if (tracker_.step(view, f.trace().exposure_ns(), out_, f.exposure_us()) != StepStatus::kOk) {
      bad_frames_->add();
      return;
    }
    publish(f, received);
  }

  void publish(const msgs::Frame& f, std::uint64_t received) {
    if (out_.acquisition_ran) acquisitions_->add();
    if (!out_.target.valid) target_missing_->add();
    if (!out_.tip.valid) tip_missing_->add();
    count_restarts(*target_restarts_, out_.target_restarts, seen_target_restarts_);
    count_restarts(*tip_restarts_, out_.tip_restarts, seen_tip_restarts_);
    msg_.trace(f.trace());
    fill_point(out_.target, msg_.target());
    fill_point(out_.tip, msg_.tip());
    msg_.target_radius_px(static_cast<float>(out_.target_radius_px));
    msg_.tracker_seq(++seq_);
    const std::uint64_t done = common::monotonic_ns();
    msg_.processing_ns(static_cast<std::uint32_t>(
        std::min<std::uint64_t>(done - received, std::numeric_limits<std::uint32_t>::max())));
    msg_.trace().features_pub_ns(done);
    if (!features_->write(msg_)) write_failures_->add();
  }

  common::Logger& log_;
  Tracker tracker_;
  rt::LockstepClock clock_;  // the follower's side: which trial, which frame was answered
  rt::Node* node_ = nullptr;
  std::optional<rt::Reader<msgs::FramePubSubType>> frames_;
  std::optional<rt::Writer<msgs::FeaturesPubSubType>> features_;
  rt::NamedCounter* bad_frames_ = nullptr;
  rt::NamedCounter* acquisitions_ = nullptr;
  rt::NamedCounter* target_missing_ = nullptr;
  rt::NamedCounter* tip_missing_ = nullptr;
  rt::NamedCounter* write_failures_ = nullptr;
  rt::NamedCounter* trial_resets_ = nullptr;
  rt::NamedCounter* target_restarts_ = nullptr;
  rt::NamedCounter* tip_restarts_ = nullptr;
  std::uint64_t seen_target_restarts_ = 0;
  std::uint64_t seen_tip_restarts_ = 0;
  TrackerOutput out_;
  msgs::Features msg_;
  std::uint64_t seq_ = 0;
  std::uint64_t last_frame_ns_ = 0;
};

}  // namespace

int run_node(const common::Cli& cli, const TrackerConfig& config, common::Logger& log,
             runtime::ShutdownSignal& shutdown) {
  rt::LifecycleHost host(rt::node_options(cli), log, shutdown);
  TrackerNode tracker(config, log);
  return host.run(tracker);
}

}  // namespace tweezers::tracker
