#include "services/tracker/node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/role.hpp"
#include "services/tracker/frame_check.hpp"
#include "services/tracker/tracker.hpp"

namespace tweezers::tracker {
namespace {

void fill_point(const FeatureEstimate& e, msgs::ImagePoint& p) {
  p.valid(e.valid);
  p.quality(static_cast<float>(e.quality));
  p.u(e.u);
  p.v(e.v);
  p.du(e.du);
  p.dv(e.dv);
  p.position_sd_px(static_cast<float>(e.sd_px));
}

}  // namespace

int run_node(const common::Cli& cli, const TrackerConfig& config, common::Logger& log,
             runtime::ShutdownSignal& shutdown) {
  runtime::Node node(runtime::node_options(cli), log);
  // Guards the tracker's state between the frame delivery thread and this one.
  std::mutex state_mutex;
  // The frame deadline is the runtime's, from --camera-rate: the same value the frame
  // writer offers, so DDS matches them (a fixed value here would be refused whenever
  // it is shorter than the writer's).
  auto frames =
      node.make_reader<msgs::FramePubSubType>(runtime::topics::kFrame, runtime::Role::kFrames);
  auto features = node.make_writer<msgs::FeaturesPubSubType>(runtime::topics::kFeatures,
                                                             runtime::Role::kFeatures);
  // A trial's features must depend on its frames only, like the servo's state machine.
  auto trials = node.make_reader<msgs::TrialControlPubSubType>(runtime::topics::kTrial,
                                                               runtime::Role::kEvents);
  auto& bad_frames = node.counter("tracker.bad_frames");
  auto& acquisitions = node.counter("tracker.acquisitions");
  auto& target_missing = node.counter("tracker.target_missing");
  auto& tip_missing = node.counter("tracker.tip_missing");
  auto& write_failures = node.counter("tracker.write_failures");
  auto& trial_resets = node.counter("tracker.trial_resets");
  // Track restarts (a feature lost, or a jump no motion explains), from the tracker's
  // counts since its last reset.
  auto& target_restarts = node.counter("tracker.target_restarts");
  auto& tip_restarts = node.counter("tracker.tip_restarts");
  std::uint64_t seen_target_restarts = 0, seen_tip_restarts = 0;
  auto count_restarts = [](runtime::NamedCounter& c, std::uint64_t now, std::uint64_t& seen) {
    c.add(now >= seen ? now - seen : now);
    seen = now;
  };
  node.start_diagnostics();

  Tracker tracker(config);
  TrackerOutput out;
  msgs::Features msg;
  msgs::TrialControl trial;
  std::uint64_t seq = 0;
  // Frames that carry their trial (the simulator's) reset the tracker when it changes, in
  // frame order; system/trial resets it only for frames that do not (a camera's), since
  // it may arrive after the trial's first frame and would make a seed's run differ.
  std::uint64_t frame_trial = 0;
  std::uint64_t last_seq = 0;  // the trial's last frame measured
  auto take_trials = [&] {
    while (trials.take(trial)) {
      if (trial.command() != msgs::TRIAL_START && trial.command() != msgs::TRIAL_STOP) continue;
      if (frame_trial != 0) continue;
      tracker.reset();
      seen_target_restarts = seen_tip_restarts = 0;
      trial_resets.add();
      log.info("trial %llu %s: tracker reset", static_cast<unsigned long long>(trial.trial_id()),
               trial.command() == msgs::TRIAL_START ? "start" : "stop");
    }
  };
  // The frame's work runs in the thread that delivers it (Reader::on_data), not in a node
  // thread woken by it: the hop costs a context switch less. This thread only keeps
  // the writer alive while no frames come and applies system/trial to a camera's frames.
  std::atomic<std::uint64_t> last_frame_ns{common::monotonic_ns()};
  const auto process_frames = [&] {
    frames.take_loaned(
        [&](const msgs::Frame& f, const auto&) {
          const std::uint64_t received = common::monotonic_ns();
          std::lock_guard lock(state_mutex);  // after the take: see Reader::on_data
          // A start that came before this frame applies to it: the sim sends a trial's
          // first frame only after the servo has answered the start, which the tracker
          // heard too.
          take_trials();
          last_frame_ns.store(received, std::memory_order_relaxed);
          if (f.trial_id() != frame_trial) {
            frame_trial = f.trial_id();
            last_seq = 0;
            if (frame_trial != 0) {
              tracker.reset();
              seen_target_restarts = seen_tip_restarts = 0;
              trial_resets.add();
            }
          }
          // The simulator resends a trial's first frame when no command answered it (a
          // link still matching): answered again, not measured again, so the filters
          // step once per frame whatever copy got through.
          if (frame_trial != 0 && f.trace().frame_seq() == last_seq) {
            if (!features.write(msg)) write_failures.add();
            return;
          }
          last_seq = f.trace().frame_seq();
          const FrameGeometry g{f.width(), f.height(),       f.roi_x(),
                                f.roi_y(), f.sensor_width(), f.sensor_height()};
          if (const char* why = check_frame_geometry(g, f.data().size())) {
            bad_frames.add();
            log.warn("frame %llu refused: %s",
                     static_cast<unsigned long long>(f.trace().frame_seq()), why);
            return;
          }
          const ImageView view{f.data().data(), f.width(), f.height(),
                               f.width(),       f.roi_x(), f.roi_y()};
          if (tracker.step(view, f.trace().exposure_ns(), out, f.exposure_us()) !=
              StepStatus::kOk) {
            bad_frames.add();
            return;
          }
          if (out.acquisition_ran) acquisitions.add();
          if (!out.target.valid) target_missing.add();
          if (!out.tip.valid) tip_missing.add();
          count_restarts(target_restarts, out.target_restarts, seen_target_restarts);
          count_restarts(tip_restarts, out.tip_restarts, seen_tip_restarts);
          msg.trace(f.trace());
          fill_point(out.target, msg.target());
          fill_point(out.tip, msg.tip());
          msg.target_radius_px(static_cast<float>(out.target_radius_px));
          msg.tracker_seq(++seq);
          const std::uint64_t done = common::monotonic_ns();
          msg.processing_ns(static_cast<std::uint32_t>(
              std::min<std::uint64_t>(done - received, std::numeric_limits<std::uint32_t>::max())));
          msg.trace().features_pub_ns(done);
          if (!features.write(msg)) write_failures.add();
        },
        4);
  };
  log.info("tracking camera/frame -> vision/features (domain %d)", node.options().domain_id);
  const auto answering = frames.on_data(process_frames);
  constexpr std::uint64_t kIdleNs = 100'000'000;
  while (!shutdown.wait_for(std::chrono::milliseconds(100))) {
    {
      std::lock_guard lock(state_mutex);
      take_trials();
    }
    // vision/features' liveliness is manual (config/qos/tweezers.xml): writes assert it,
    // and this does while no frames come, so an idle tracker is not reported lost.
    if (common::monotonic_ns() - last_frame_ns.load(std::memory_order_relaxed) > kIdleNs) {
      features.assert_liveliness();
    }
  }
  node.publish_diagnostics();
  return 0;
}

}  // namespace tweezers::tracker
