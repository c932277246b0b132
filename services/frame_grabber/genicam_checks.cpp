#include "services/frame_grabber/genicam_checks.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

namespace {

[[noreturn]] void refuse(const std::string& camera, const std::string& what) {
  throw SourceError("camera " + camera + ": " + what);
}

}  // namespace

void check_integer(const std::string& camera, const std::string& feature, std::int64_t value,
                   const IntegerRange& range) {
  std::ostringstream allowed;
  allowed << range.min << ".." << range.max;
  if (range.increment > 1) allowed << " in steps of " << range.increment;
  if (value < range.min || value > range.max) {
    refuse(camera, feature + " " + std::to_string(value) + " is outside the camera's range " +
                       allowed.str());
  }
  if (range.increment > 1 && (value - range.min) % range.increment != 0) {
    refuse(camera, feature + " " + std::to_string(value) + " is not a step of the camera's range " +
                       allowed.str());
  }
}

void check_float(const std::string& camera, const std::string& feature, double value, double min,
                 double max) {
  if (!(value >= min && value <= max)) {
    std::ostringstream m;
    m << feature << " " << value << " is outside the camera's range " << min << ".." << max;
    refuse(camera, m.str());
  }
}

void check_choice(const std::string& camera, const std::string& feature, const std::string& value,
                  const std::vector<std::string>& available) {
  for (const auto& a : available)
    if (a == value) return;
  std::string list;
  for (const auto& a : available) list += (list.empty() ? "" : ", ") + a;
  refuse(camera, feature + " '" + value + "' is not one the camera offers (" +
                     (list.empty() ? "none" : list) + ")");
}

PixelDepth pixel_depth(const std::string& pixel_format) {
  if (pixel_format == "Mono8") return PixelDepth::k8;
  if (pixel_format == "Mono10") return PixelDepth::k10;
  if (pixel_format == "Mono12") return PixelDepth::k12;
  if (pixel_format == "Mono16") return PixelDepth::k16;
  throw std::invalid_argument("PixelFormat '" + pixel_format +
                              "' is not supported: Mono8, or Mono10, Mono12 or Mono16 (shifted "
                              "to 8 bit); colour, Bayer and packed formats are refused");
}

bool copy_mono(const std::uint8_t* src, std::size_t src_bytes, PixelDepth depth, int width,
               int height, std::uint8_t* out, std::size_t out_bytes) noexcept {
  if (width <= 0 || height <= 0) return false;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (out_bytes < n) return false;
  if (depth == PixelDepth::k8) {
    if (src_bytes < n) return false;
    std::memcpy(out, src, n);
    return true;
  }
  if (src_bytes < 2 * n) return false;
  const int shift = static_cast<int>(depth) - 8;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<unsigned>(src[2 * i] | (src[2 * i + 1] << 8));
    out[i] = static_cast<std::uint8_t>(std::min(255U, v >> shift));
  }
  return true;
}

}  // namespace tweezers::frame_grabber
