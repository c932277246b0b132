#pragma once
// Where the trial videos and filmstrips go and how they are encoded: the options, a check
// made before any trial runs (the directory takes files, OpenCV's FFmpeg backend encodes
// the codec into an .mp4), and an MP4 file that is read back when closed, so a file
// reported written is one that opens.
#include <cstddef>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

#include "services/trials/filmstrip.hpp"

namespace tweezers::trials {

class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoOptions {
  std::string dir;             // where the files go
  bool video = false;          // video_<scenario>_<n>.mp4 per trial
  bool filmstrip = false;      // filmstrip_<scenario>_<n>.png per trial
  std::string codec = "avc1";  // FourCC: avc1 (H.264, plays in browsers) or mp4v (MPEG-4 Part 2)
  double fps = 50.0;           // playback rate: one video frame per camera frame
  std::size_t queue_frames = 600;  // frames between the delivery thread and the encoder
  int max_width = 640;             // frames wider are box-averaged by an integer factor
  // SCHED_FIFO priority of the video's DDS threads (its own participant's: the frame copy
  // and the small topics' transport; 0: normal). The frame writer's pool holds 4 frames
  // and the features' writer one sample: a reader that waits longer loses them. In real
  // time below the pipeline's (80-90 in config/launch/sim.yaml), which it must not delay;
  // in lockstep above it (read_video_options).
  int copy_priority = 70;
  FilmstripOptions strip;

  bool enabled() const { return video || filmstrip; }
};

// Throws VideoError naming the directory when it cannot be made or written to, and the
// codec and backend when OpenCV cannot write (and read back) a probe .mp4 there.
void check_video_output(const VideoOptions& o);

// The FourCC code of a 4-character codec name; throws VideoError on any other length.
int fourcc_of(const std::string& codec);

class Mp4File {
 public:
  // Opens path for frames of `size` (BGR); throws VideoError naming path and codec.
  Mp4File(const std::string& path, const std::string& codec, double fps, cv::Size size);
  Mp4File(const Mp4File&) = delete;
  Mp4File& operator=(const Mp4File&) = delete;

  // bgr must be `size`; other sizes are resized to it.
  void write(const cv::Mat& bgr);
  // Finishes the file and opens it again with cv::VideoCapture; throws VideoError when it
  // does not open or holds no frame.
  void close();
  std::size_t frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  cv::Size size_;
  cv::VideoWriter writer_;
  std::size_t frames_ = 0;
};

// Writes a PNG; throws VideoError naming the path.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace tweezers::trials
