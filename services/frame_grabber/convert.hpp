#pragma once
// Any decoded image (grey, BGR, BGRA, 8 or 16 bit) to mono8, cropped to an ROI, into a
// caller's buffer with stride == ROI width.
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>

#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

// Fills info's sizes and ROI origin. False with error set (what is wrong) when the ROI
// does not fit the image, the buffer is too small or the format is not convertible.
// scratch holds the conversion so steady-state grabs reuse its memory.
bool to_mono8(const cv::Mat& in, const Roi& roi, std::span<std::uint8_t> out, cv::Mat& scratch,
              FrameInfo& info, std::string& error);

}  // namespace tweezers::frame_grabber
