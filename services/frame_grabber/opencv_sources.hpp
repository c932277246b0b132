#pragma once
// Sources read through OpenCV: a V4L2 camera or a video file (cv::VideoCapture), and an
// image sequence (a folder or a glob pattern, files in name order).
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

// A camera ("0", "/dev/video2") through V4L2, or a video file. Throws SourceError naming
// the device or file when it cannot be opened.
class CaptureSource final : public FrameSource {
 public:
  enum class Kind { kCamera, kVideoFile };
  CaptureSource(Kind kind, const std::string& device_or_path, const Roi& roi, bool loop);
  GrabStatus grab(std::span<std::uint8_t> out, FrameInfo& info) override;
  const std::string& error() const override { return error_; }
  std::string describe() const override;

 private:
  Kind kind_;
  std::string name_;
  Roi roi_;
  bool loop_;
  cv::VideoCapture capture_;
  cv::Mat frame_, scratch_;
  std::string error_;
  std::uint64_t index_ = 0;
};

// Files of a folder (.png .pgm .ppm .bmp .tif .tiff .jpg, sorted by name) or of a glob
// pattern ("frames/*.png", sorted). Throws SourceError when nothing matches. A file that
// cannot be decoded fails its grab (naming it); the next grab moves on to the next file.
class ImageSequenceSource final : public FrameSource {
 public:
  ImageSequenceSource(const std::string& folder_or_glob, const Roi& roi, bool loop);
  GrabStatus grab(std::span<std::uint8_t> out, FrameInfo& info) override;
  const std::string& error() const override { return error_; }
  std::string describe() const override;
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::string spec_;
  std::vector<std::string> files_;
  Roi roi_;
  bool loop_;
  std::size_t next_ = 0;
  cv::Mat scratch_;
  std::string error_;
  std::uint64_t index_ = 0;
};

}  // namespace tweezers::frame_grabber
