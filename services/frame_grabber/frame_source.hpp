#pragma once
// The one interface every camera source implements: grab the next frame as mono8,
// cropped to the configured ROI, into a caller's buffer (the loaned camera/frame sample's
// data array), stamped at capture. Sources own their device; grab() is called from one
// thread.
#include <atomic>
#include <cstdint>
#include <span>
#include <stdexcept>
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
  std::uint64_t capture_ns = 0;  // CLOCK_MONOTONIC at the end of the frame's exposure
  std::uint64_t index = 0;       // frames delivered by this source so far, from 0
  // Frame.seq: the camera's own frame counter where it has one (gaps are frames lost
  // before this one), else index.
  std::uint64_t seq = 0;
  std::uint64_t lost_before = 0;  // frames the source knows it lost just before this one
  std::uint32_t exposure_us = 0;  // the exposure the camera reports (0: unknown, use config)
  std::uint64_t ready_ns = 0;     // CLOCK_MONOTONIC when the source had the frame (0: unknown)
  std::uint64_t camera_ns = 0;    // the camera's own timestamp, unmapped (0: none)
};

class SourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class GrabStatus {
  kOk,     // a frame was written
  kError,  // this frame failed (error() says why); the next grab() may succeed
  kEnd,    // the source has no more frames (end of a file or sequence without loop)
  kNone,   // no frame this time and nothing for the caller to count: the source counts
           // its own losses (a camera timeout, an incomplete buffer, a reconnect)
};

// A camera source's own counts, read by the node's diagnostics thread while grab() runs.
struct SourceHealth {
  std::atomic<std::uint64_t> fault{0};   // 1 while the camera is lost or silent, else 0
  std::atomic<std::uint64_t> faults{0};  // times it was lost or fell silent
  std::atomic<std::uint64_t> reconnects{0};
  std::atomic<std::uint64_t> reconnect_failures{0};
  std::atomic<std::uint64_t> incomplete{0};  // buffers missing packets: never published
  std::atomic<std::uint64_t> lost{0};        // frames missing from the camera's frame ids
  std::atomic<std::uint64_t> timeouts{0};    // waits for a frame that ended without one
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
  // A camera that can be lost and found again says how it is doing; files do not.
  virtual const SourceHealth* health() const { return nullptr; }
};

}  // namespace tweezers::frame_grabber
