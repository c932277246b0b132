#pragma once
// A GenICam feature's requested value against the camera's own range or choices, refused
// with a message naming the camera, the feature, the value and what the camera allows.
// Plain data, so the messages are tested without a camera.
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::frame_grabber {

struct IntegerRange {
  std::int64_t min = 0;
  std::int64_t max = 0;
  std::int64_t increment = 1;
};

// Throw SourceError: "camera C: Width 3000 is outside the camera's range 1..2048".
void check_integer(const std::string& camera, const std::string& feature, std::int64_t value,
                   const IntegerRange& range);
void check_float(const std::string& camera, const std::string& feature, double value, double min,
                 double max);
void check_choice(const std::string& camera, const std::string& feature, const std::string& value,
                  const std::vector<std::string>& available);

// The pixel formats the grabber takes: Mono8 as is, Mono10/12/16 (16-bit containers,
// little endian) shifted to 8 bit. Packed and colour formats are refused.
enum class PixelDepth { k8 = 8, k10 = 10, k12 = 12, k16 = 16 };
// Throws std::invalid_argument listing the supported formats.
PixelDepth pixel_depth(const std::string& pixel_format);

// width * height pixels of src (row-major, no padding) -> mono8 in out. False if src or
// out is too small.
bool copy_mono(const std::uint8_t* src, std::size_t src_bytes, PixelDepth depth, int width,
               int height, std::uint8_t* out, std::size_t out_bytes) noexcept;

}  // namespace tweezers::frame_grabber
