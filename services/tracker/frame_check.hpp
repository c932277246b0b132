#pragma once
// A camera/frame's header is data from the network: its sizes are checked before its
// pixels are read, so a bad header is counted, never a read past the payload.
#include <cstddef>

namespace tweezers::tracker {

struct FrameGeometry {
  int width = 0;
  int height = 0;
  int roi_x = 0;
  int roi_y = 0;
  int sensor_width = 0;  // 0 = not given (the ROI is then not checked against it)
  int sensor_height = 0;
};

// nullptr when the frame is usable, else what is wrong with it.
inline const char* check_frame_geometry(const FrameGeometry& g, std::size_t capacity) noexcept {
  if (g.width < 2 || g.height < 2) return "width or height below 2";
  if (static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) > capacity)
    return "width * height exceeds the data array";
  if (g.sensor_width > 0 && g.roi_x + g.width > g.sensor_width)
    return "roi_x + width exceeds sensor_width";
  if (g.sensor_height > 0 && g.roi_y + g.height > g.sensor_height)
    return "roi_y + height exceeds sensor_height";
  return nullptr;
}

}  // namespace tweezers::tracker
