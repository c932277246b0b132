#include "services/frame_grabber/convert.hpp"

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace tweezers::frame_grabber {

bool to_mono8(const cv::Mat& in, const Roi& roi, std::span<std::uint8_t> out, cv::Mat& scratch,
              FrameInfo& info, std::string& error) {
  if (in.empty() || in.dims != 2) {
    error = "empty image";
    return false;
  }
  const int w = roi.width > 0 ? roi.width : in.cols - roi.x;
  const int h = roi.height > 0 ? roi.height : in.rows - roi.y;
  if (roi.x < 0 || roi.y < 0 || w <= 0 || h <= 0 || roi.x + w > in.cols || roi.y + h > in.rows) {
    error = "roi " + std::to_string(roi.x) + "," + std::to_string(roi.y) + " " + std::to_string(w) +
            "x" + std::to_string(h) + " does not fit the " + std::to_string(in.cols) + "x" +
            std::to_string(in.rows) + " image";
    return false;
  }
  if (static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > out.size()) {
    error = std::to_string(w) + "x" + std::to_string(h) + " does not fit the frame buffer of " +
            std::to_string(out.size()) + " bytes";
    return false;
  }
  // Crop first: only the ROI is converted.
  const cv::Mat view = in(cv::Rect(roi.x, roi.y, w, h));
  const cv::Mat* grey = &view;
  switch (view.channels()) {
    case 1:
      break;
    case 3:
      cv::cvtColor(view, scratch, cv::COLOR_BGR2GRAY);
      grey = &scratch;
      break;
    case 4:
      cv::cvtColor(view, scratch, cv::COLOR_BGRA2GRAY);
      grey = &scratch;
      break;
    default:
      error = std::to_string(view.channels()) + "-channel images are not supported";
      return false;
  }
  cv::Mat converted;
  if (grey->depth() == CV_16U) {
    // 16-bit cameras: keep the top 8 bits.
    grey->convertTo(converted, CV_8U, 1.0 / 256.0);
    grey = &converted;
  } else if (grey->depth() != CV_8U) {
    error = "unsupported pixel depth " + std::to_string(grey->depth());
    return false;
  }
  for (int y = 0; y < h; ++y) {
    std::memcpy(out.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w),
                grey->ptr<std::uint8_t>(y), static_cast<std::size_t>(w));
  }
  info.width = w;
  info.height = h;
  info.roi_x = roi.x;
  info.roi_y = roi.y;
  info.sensor_width = in.cols;
  info.sensor_height = in.rows;
  return true;
}

}  // namespace tweezers::frame_grabber
