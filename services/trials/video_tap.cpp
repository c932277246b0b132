#include "services/trials/video_tap.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <thread>

#include "common/clock.hpp"
#include "runtime/observer.hpp"
#include "services/trials/outcome_stats.hpp"

namespace tweezers::trials {

namespace msgs = tweezers::msgs;
namespace tr = tweezers::runtime;

namespace {

// Between trials the encoder catches up; longer than this and the next trial goes unrecorded.
constexpr std::chrono::seconds kEncodeWait{120};

// Every sample of the small topics (a frame's overlay needs its own), by the transports,
// matching whatever deadline the writers offer.
tr::EntityOverrides side_overrides(const char* topic, tr::Role role) {
  tr::EntityOverrides o = tr::observer_overrides(topic, role, /*every_sample=*/true,
                                                 /*track_liveliness=*/false);
  o.deadline = std::chrono::nanoseconds(0);
  o.depth = 2048;
  return o;
}

tr::EntityOverrides frame_overrides() {
  tr::EntityOverrides o = tr::observer_overrides(tr::topics::kFrame, tr::Role::kFrames,
                                                 /*every_sample=*/false,
                                                 /*track_liveliness=*/false);
  o.deadline = std::chrono::nanoseconds(0);
  return o;
}

const char* strategy_name(msgs::Strategy s) {
  switch (s) {
    case msgs::STRATEGY_PLANE:
      return "plane";
    case msgs::STRATEGY_UPWARD:
      return "upward";
    case msgs::STRATEGY_DOWNWARD:
      return "downward";
    default:
      return "none";
  }
}

const char* grasp_name(msgs::GraspState g) {
  switch (g) {
    case msgs::GRASP_WAIT:
      return "wait";
    case msgs::GRASP_APPROACH:
      return "approach";
    case msgs::GRASP_CLOSE:
      return "close";
    case msgs::GRASP_VERIFY:
      return "verify";
    case msgs::GRASP_DONE:
      return "done";
    case msgs::GRASP_FAILED:
      return "failed";
  }
  return "?";
}

TrackedPoint point_of(const msgs::ImagePoint& p) {
  return {p.valid(), p.u(), p.v()};
}

}  // namespace

void declare_video_options(common::Cli& cli) {
  cli.flag("video",
           "write an MP4 per trial into --out (video_<scenario>_<n>.mp4): the camera frames "
           "with the tracked target (orange ring) and tip (cyan cross), the servo's strategy, "
           "phase and grasp state, and the outcome; one video frame per camera frame");
  cli.flag("filmstrip",
           "write a PNG per trial into --out (filmstrip_<scenario>_<n>.png): a frame every "
           "33 ms from the tracker's first sight of the grain to the outcome, side by side, "
           "each cropped round the grain and the tip (the paper's Figs. 11-13)");
  cli.option("video-codec", "FOURCC",
             "--video's codec through OpenCV's FFmpeg backend: avc1 (H.264) or mp4v (MPEG-4 "
             "Part 2)",
             "avc1");
  cli.option("video-fps", "FPS",
             "--video's playback rate (50: a 500 fps camera at a tenth of real time)", "50");
  cli.option("video-queue", "N",
             "frames held between the frame reader and the encoder (0.33 MB each); a frame "
             "that finds it full is dropped and counted",
             "600");
}

VideoOptions read_video_options(const common::Cli& cli, const std::string& out_dir, bool realtime) {
  VideoOptions o;
  o.dir = out_dir;
  // Lockstep has no deadline to keep: the copy may pre-empt the pipeline (and a busy
  // machine's other real-time work) rather than lose frames; real time keeps it below.
  o.copy_priority = realtime ? 70 : 95;
  o.video = cli.has("video");
  o.filmstrip = cli.has("filmstrip");
  o.codec = cli.get("video-codec");
  if (o.codec.size() != 4)
    throw common::CliError("--video-codec '" + o.codec + "' is not a FourCC (avc1, mp4v)");
  o.fps = cli.get_double("video-fps");
  if (!(o.fps >= 1.0 && o.fps <= 1000.0)) throw common::CliError("--video-fps must be 1..1000");
  const long long q = cli.get_int("video-queue");
  if (q < 1 || q > 20000) throw common::CliError("--video-queue must be 1..20000 frames");
  o.queue_frames = static_cast<std::size_t>(q);
  return o;
}

namespace {

// Runs fn in a thread at SCHED_FIFO `priority` (0: normal), so the DDS threads it creates
// (a participant's transport receive threads, a data-sharing reader's listener) inherit
// it; rethrows what fn threw.
void at_priority(int priority, common::Logger& log, const std::function<void()>& fn) {
  std::exception_ptr error;
  std::thread t([&] {
    if (priority > 0) {
      sched_param param{};
      param.sched_priority = priority;
      if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
        log.warn(
            "video: SCHED_FIFO %d not permitted (%s): on a busy machine frames and "
            "features may be lost before the runner takes them",
            priority, std::strerror(rc));
      }
    }
    try {
      fn();
    } catch (...) {
      error = std::current_exception();
    }
  });
  t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

VideoTap::VideoTap(const tr::NodeOptions& node_options, const VideoOptions& options,
                   common::Logger& log)
    : o_(options), log_(log), queue_(options.queue_frames, [&] {
        const int f = downscale_factor(msgs::FRAME_MAX_WIDTH, msgs::FRAME_MAX_HEIGHT,
                                       options.max_width, msgs::FRAME_MAX_BYTES);
        return static_cast<std::size_t>(msgs::FRAME_MAX_WIDTH / f) * (msgs::FRAME_MAX_HEIGHT / f);
      }()) {
  // A participant of its own, its threads at the copy's priority: the runner's, at normal
  // scheduling, lets a busy machine starve its transport threads until the small topics'
  // samples (the features' writer keeps one) are overwritten before they are read.
  at_priority(o_.copy_priority, log, [&] {
    tr::NodeOptions no = node_options;  // same name: the same identity under DDS Security
    no.realtime_dds_threads = true;
    node_.emplace(no, log);
    features_.emplace(node_->make_reader<msgs::FeaturesPubSubType>(
        tr::topics::kFeatures, tr::Role::kFeatures,
        side_overrides(tr::topics::kFeatures, tr::Role::kFeatures)));
    status_.emplace(node_->make_reader<msgs::ServoStatusPubSubType>(
        tr::topics::kServoStatus, tr::Role::kStatus,
        side_overrides(tr::topics::kServoStatus, tr::Role::kStatus)));
    truth_.emplace(node_->make_reader<msgs::GroundTruthPubSubType>(
        tr::topics::kGroundTruth, tr::Role::kStatus,
        side_overrides(tr::topics::kGroundTruth, tr::Role::kStatus)));
    frames_.emplace(node_->make_reader<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames,
                                                              frame_overrides()));
  });
  sink_.emplace(o_, queue_, [this](SideData& side) { poll(side); });
  callback_ = frames_->on_data([this] {
    constexpr int kBatch = 8;
    while (frames_->take_loaned([this](const msgs::Frame& f, const auto&) { copy_frame(f); },
                                kBatch) == kBatch) {
    }
  });
  // The pipeline is up; this participant's discovery takes a moment more.
  const auto wait = std::chrono::seconds(10);
  if (!frames_->wait_for_matched(1, wait) || !features_->wait_for_matched(1, wait) ||
      !status_->wait_for_matched(1, wait) || !truth_->wait_for_matched(1, wait)) {
    log.warn(
        "video: not every writer matched within 10 s (frames %d, features %d, status %d, "
        "ground truth %d): the first trial's video may lack them",
        frames_->matched(), features_->matched(), status_->matched(), truth_->matched());
  }
}

void VideoTap::copy_frame(const msgs::Frame& f) noexcept {
  if (!sink_->accepting(f.trial_id())) return;
  FrameSlot* slot = queue_.acquire();
  if (slot == nullptr) return;  // counted by the queue
  const int factor = downscale_factor(f.width(), f.height(), o_.max_width, queue_.slot_bytes());
  if (!downscale_mono8(f.data().data(), f.width(), f.height(), f.width(), factor,
                       slot->pixels.data(), slot->pixels.size(), slot->width, slot->height)) {
    queue_.abandon(slot);
    return;
  }
  slot->trial_id = f.trial_id();
  slot->frame_seq = f.trace().frame_seq();
  slot->exposure_ns = f.trace().exposure_ns();
  slot->arrived_ns = common::monotonic_ns();
  // A box of factor x factor sensor pixels is centred (factor - 1) / 2 past its first.
  slot->place = {f.roi_x() + (factor - 1) / 2.0, f.roi_y() + (factor - 1) / 2.0, 1.0 / factor};
  queue_.commit(slot);
}

void VideoTap::poll(SideData& side) {
  msgs::Features f;
  while (features_->take(f)) {
    side.features[f.trace().frame_seq()] = {point_of(f.target()), point_of(f.tip()),
                                            f.target_radius_px()};
  }
  msgs::ServoStatus st;
  while (status_->take(st)) {
    side.status[st.trace().frame_seq()] = {st.trial_id(), strategy_name(st.strategy()), st.phase(),
                                           grasp_name(st.grasp())};
  }
  msgs::GroundTruth g;
  while (truth_->take(g)) {
    const int o = static_cast<int>(g.outcome());
    const bool decided = o > 0 && o < static_cast<int>(kOutcomeNames.size());
    side.truth[g.frame_seq()] = {g.trial_id(),
                                 g.sim_time(),
                                 {g.target_visible(), g.target_u(), g.target_v()},
                                 {true, g.tip_u(), g.tip_v()},
                                 decided ? kOutcomeNames[static_cast<std::size_t>(o) - 1] : "",
                                 g.outcome() == msgs::OUTCOME_GRASPED};
  }
}

void VideoTap::begin_trial(const TrialInfo& t) {
  sink_->begin_trial(t, kEncodeWait);
}

void VideoTap::end_trial(std::uint64_t trial_id, const std::string& outcome, bool grasped) {
  sink_->end_trial(trial_id, outcome, grasped);
}

bool VideoTap::finish(common::Logger& log) {
  if (finished_) return true;
  finished_ = true;
  callback_.clear();
  const VideoStats s = sink_->stop();
  std::fputs(format_video_stats(s, o_.dir).c_str(), stderr);
  for (const std::string& e : s.errors) log.error("video: %s", e.c_str());
  return s.errors.empty();
}

}  // namespace tweezers::trials
