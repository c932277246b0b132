#pragma once
// The DDS shell of tweezers-trials --video / --filmstrip: an observer's readers on
// camera/frame, vision/features, servo/status and sim/ground_truth in the runner's node.
// Frames are copied out of their data-sharing loan at once, in Fast DDS's delivery thread,
// into a FrameQueue slot (dropped and counted when none is free); the small topics are
// taken by the video thread (video_sink.hpp), which draws and encodes.
#include <cstdint>
#include <optional>
#include <string>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "services/trials/frame_queue.hpp"
#include "services/trials/video_sink.hpp"

namespace tweezers::trials {

// --video, --filmstrip, --video-codec, --video-fps, --video-queue.
void declare_video_options(common::Cli& cli);
// The options given, files into out_dir; throws common::CliError on a bad value.
VideoOptions read_video_options(const common::Cli& cli, const std::string& out_dir, bool realtime);

class VideoTap {
 public:
  // A participant of its own on node_options' domain (its threads, and the frame copy, at
  // VideoOptions::copy_priority); waits until the pipeline's writers match it.
  VideoTap(const runtime::NodeOptions& node_options, const VideoOptions& options,
           common::Logger& log);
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
  void poll(SideData& side);

  VideoOptions o_;
  common::Logger& log_;
  FrameQueue queue_;
  std::optional<runtime::Node> node_;  // made, with the readers, in a real-time thread
  std::optional<runtime::Reader<msgs::FeaturesPubSubType>> features_;
  std::optional<runtime::Reader<msgs::ServoStatusPubSubType>> status_;
  std::optional<runtime::Reader<msgs::GroundTruthPubSubType>> truth_;
  std::optional<runtime::Reader<msgs::FramePubSubType>> frames_;
  std::optional<VideoSink> sink_;  // after the readers it polls, before the frame callback
  bool finished_ = false;
  runtime::DataCallback callback_;  // last: stops before the rest goes
};

}  // namespace tweezers::trials
