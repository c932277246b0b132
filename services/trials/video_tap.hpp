#pragma once
// The DDS shell of tweezers-trials --video / --filmstrip: an observer's readers on
// camera/frame, vision/features, servo/status and sim/ground_truth in the runner's node.
// Frames are copied out of their data-sharing loan at once, in Fast DDS's delivery thread,
// into a FrameQueue slot (dropped and counted when none is free); the small topics are
// taken by the video thread (video_sink.hpp), which draws and encodes.
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "services/runtime/node.hpp"
#include "services/trials/frame_queue.hpp"
#include "services/trials/video_sink.hpp"

namespace tweezers::trials {

// --video, --filmstrip, --video-codec, --video-fps, --video-queue.
void declare_video_options(common::Cli& cli);
// The options given, files into out_dir; throws common::CliError on a bad value.
VideoOptions read_video_options(const common::Cli& cli, const std::string& out_dir, bool realtime);

class VideoTap {
 public:
  VideoTap(runtime::Node& node, const VideoOptions& options, common::Logger& log);
  VideoTap(const VideoTap&) = delete;
  VideoTap& operator=(const VideoTap&) = delete;

  // Before the runner starts trial t: waits for the previous trial's files (a few seconds
  // of encoding, while the pipeline idles).
  void begin_trial(const TrialInfo& t);
  void end_trial(std::uint64_t trial_id, const std::string& outcome, bool grasped);
  // Stops taking frames, writes what is queued, prints the counts (stderr) and logs each
  // error; false when a file could not be written.
  bool finish(common::Logger& log);

 private:
  void copy_frame(const msgs::Frame& f) noexcept;
  // Once, in the delivery thread: VideoOptions::copy_priority.
  void raise_copy_priority() noexcept;
  void poll(SideData& side);

  VideoOptions o_;
  common::Logger& log_;
  const std::thread::id owner_ = std::this_thread::get_id();
  std::atomic<bool> priority_set_{false};
  FrameQueue queue_;
  runtime::Reader<msgs::FeaturesPubSubType> features_;
  runtime::Reader<msgs::ServoStatusPubSubType> status_;
  runtime::Reader<msgs::GroundTruthPubSubType> truth_;
  runtime::Reader<msgs::FramePubSubType> frames_;
  VideoSink sink_;  // after the readers it polls, before the frame callback that feeds it
  bool finished_ = false;
  runtime::DataCallback callback_;  // last: stops before the rest goes
};

}  // namespace tweezers::trials
