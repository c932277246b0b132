#pragma once
// The one interface every camera source implements: grab the next frame as mono8,
// cropped to the configured ROI, into a caller's buffer (the loaned camera/frame sample's
// data array), stamped at capture. Sources own their device; grab() is called from one
// thread.
#include <cstdint>
#include <span>
#include <string>

namespace tweezers::frame_grabber {

// A region of the source's image in its pixels; width or height 0 = the whole image.
struct Roi {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct FrameInfo {
  int width = 0;  // of the data written (the ROI), stride == width
  int height = 0;
  int roi_x = 0;  // ROI origin on the sensor
  int roi_y = 0;
  int sensor_width = 0;  // the source's full image
  int sensor_height = 0;
  std::uint64_t capture_ns = 0;  // CLOCK_MONOTONIC when the frame was handed over
  std::uint64_t index = 0;       // frames delivered by this source so far, from 0
};

enum class GrabStatus {
  kOk,     // a frame was written
  kError,  // this frame failed (error() says why); the next grab() may succeed
  kEnd,    // the source has no more frames (end of a file or sequence without loop)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Writes width * height bytes of mono8 into out (too small an out is an error).
  virtual GrabStatus grab(std::span<std::uint8_t> out, FrameInfo& info) = 0;
  // Why the last grab() failed, naming the device or file.
  virtual const std::string& error() const = 0;
  // "camera /dev/video0", "video clip.avi", "images 120 files in frames/"
  virtual std::string describe() const = 0;
};

}  // namespace tweezers::frame_grabber
