#pragma once
// A read-only view of a mono8 image that may be a region of the sensor. Pixel (x, y) of
// the view is sensor pixel (origin_x + x, origin_y + y); pixel centres sit at integer
// coordinates (the OpenCV convention), so a feature at local (x, y) is reported at
// (origin_x + x, origin_y + y) in full-sensor pixels.
#include <cmath>
#include <cstdint>

namespace tweezers::tracker {

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;
  int origin_x = 0;
  int origin_y = 0;

  std::uint8_t at(int x, int y) const noexcept {
    return data[static_cast<std::ptrdiff_t>(y) * stride + x];
  }
  bool contains(double x, double y) const noexcept {
    return x >= 0.0 && y >= 0.0 && x <= static_cast<double>(width - 1) &&
           y <= static_cast<double>(height - 1);
  }
};

// Bilinear sample at local (x, y); false when (x, y) is outside the image, so edge
// searches near the border drop the sample instead of reading out of bounds.
inline bool sample_bilinear(const ImageView& img, double x, double y, double& out) noexcept {
  if (!img.contains(x, y)) return false;
  int x0 = static_cast<int>(x);
  int y0 = static_cast<int>(y);
  if (x0 >= img.width - 1) x0 = img.width - 2;
  if (y0 >= img.height - 1) y0 = img.height - 2;
  if (x0 < 0 || y0 < 0) return false;  // images narrower than 2 px
  const double fx = x - x0;
  const double fy = y - y0;
  const std::uint8_t* p = img.data + static_cast<std::ptrdiff_t>(y0) * img.stride + x0;
  const double top = p[0] + fx * (p[1] - p[0]);
  const double bottom = p[img.stride] + fx * (p[img.stride + 1] - p[img.stride]);
  out = top + fy * (bottom - top);
  return true;
}

// As sample_bilinear, for callers that checked (x, y) is inside (contains()).
inline double bilinear_inside(const ImageView& img, double x, double y) noexcept {
  int x0 = static_cast<int>(x);
  int y0 = static_cast<int>(y);
  x0 = x0 < img.width - 1 ? x0 : img.width - 2;
  y0 = y0 < img.height - 1 ? y0 : img.height - 2;
  const double fx = x - x0;
  const double fy = y - y0;
  const std::uint8_t* p = img.data + static_cast<std::ptrdiff_t>(y0) * img.stride + x0;
  const double top = p[0] + fx * (p[1] - p[0]);
  const double bottom = p[img.stride] + fx * (p[img.stride + 1] - p[img.stride]);
  return top + fy * (bottom - top);
}

}  // namespace tweezers::tracker
