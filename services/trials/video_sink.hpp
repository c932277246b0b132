#pragma once
// The video thread of tweezers-trials --video / --filmstrip: takes the frames the delivery
// thread copied into the FrameQueue, pairs each with the tracker's features, the servo's
// status and the sim's ground truth of the same frame (plain data, polled from the DDS
// shell through SidePoll), draws them (frame_overlay.hpp) and writes one MP4 and one
// filmstrip PNG per trial. One trial is recorded at a time: begin_trial waits until the
// previous trial's files are closed, between trials, so the encoder catches up while the
// pipeline idles and nothing in it waits on the runner.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "services/trials/filmstrip.hpp"
#include "services/trials/frame_overlay.hpp"
#include "services/trials/frame_queue.hpp"
#include "services/trials/video_output.hpp"

namespace tweezers::trials {

struct FeaturesSample {
  TrackedPoint target;
  TrackedPoint tip;
  double target_radius_px = 0.0;
};

struct StatusSample {
  std::uint64_t trial_id = 0;
  std::string strategy;
  int phase = 0;
  std::string grasp;
};

struct TruthSample {
  std::uint64_t trial_id = 0;
  double t_s = 0.0;
  TrackedPoint target;  // valid while the grain is in view
  TrackedPoint tip;
  std::string outcome;  // "" while running
  bool grasped = false;
};

// What arrived on the small topics, by frame_seq. SidePoll adds to it in the video thread.
struct SideData {
  std::map<std::uint64_t, FeaturesSample> features;
  std::map<std::uint64_t, StatusSample> status;
  std::map<std::uint64_t, TruthSample> truth;
};
using SidePoll = std::function<void(SideData&)>;

struct TrialInfo {
  std::uint64_t trial_id = 0;
  std::string scenario;
  std::size_t index = 0;  // the trial's number within its scenario
  std::uint64_t seed = 0;
};

struct VideoStats {
  std::size_t trials = 0;  // begun
  std::size_t videos = 0;
  std::size_t filmstrips = 0;
  std::size_t trials_skipped = 0;  // the previous trial was still being encoded
  std::uint64_t frames_drawn = 0;
  std::uint64_t frames_dropped = 0;           // no free queue slot
  std::uint64_t frames_missed = 0;            // frame_seq gaps in a trial: never reached the runner
  std::uint64_t frames_late = 0;              // came after their trial's files were closed
  std::uint64_t frames_untimed = 0;           // no ground truth: timed by their exposure stamps
  std::uint64_t frames_without_features = 0;  // none came for the frame: no markers on it
  std::size_t queue_peak = 0;
  std::vector<std::string> files;
  std::vector<std::string> errors;
};

// "video: 3 videos, 3 filmstrips in DIR; 1203 frames drawn, 0 dropped (queue full), ..."
std::string format_video_stats(const VideoStats& s, const std::string& dir);

class VideoSink {
 public:
  VideoSink(VideoOptions options, FrameQueue& queue, SidePoll poll);
  ~VideoSink();
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  // The runner's thread, before it starts the trial: waits up to `wait` for the previous
  // trial's files; false (the trial is not recorded, counted) when they are not done.
  bool begin_trial(const TrialInfo& t, std::chrono::milliseconds wait);
  // After the trial: outcome is the runner's word for it (used when no ground truth said).
  void end_trial(std::uint64_t trial_id, const std::string& outcome, bool grasped);
  // The frame taker's question, in the delivery thread: is a frame of this trial wanted?
  bool accepting(std::uint64_t trial_id) const noexcept {
    return trial_id != 0 && trial_id == accepting_.load(std::memory_order_acquire);
  }
  // Draws what is queued, closes the files and stops the thread.
  VideoStats stop();

 private:
  struct Open;  // the trial being drawn (the video thread's own)

  void run();
  void process(FrameSlot& slot);
  void await_side_data(const FrameSlot& slot);
  std::optional<FrameState> state_for(const FrameSlot& slot);
  void open_trial(const TrialInfo& info, const FrameSlot& first);
  void finish_trial();
  void close_files(Open& t);
  bool active_ended(std::string& outcome, bool& grasped);

  VideoOptions o_;
  FrameQueue& queue_;
  SidePoll poll_;
  SideData side_;
  std::unique_ptr<Open> open_;
  VideoStats stats_;  // the video thread's, until stop() joins it

  std::atomic<std::uint64_t> accepting_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // guards the fields below
  std::condition_variable done_;
  std::optional<TrialInfo> active_;  // begun, not yet finished by the video thread
  bool ended_ = false;
  std::string end_outcome_;
  bool end_grasped_ = false;
  std::size_t begun_ = 0;
  std::size_t skipped_ = 0;
  std::thread thread_;  // last: started when the rest exists
};

}  // namespace tweezers::trials
