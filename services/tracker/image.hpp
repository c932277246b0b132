#pragma once
// A read-only view of a mono8 image that may be a region of the sensor. Pixel (x, y) of
// the view is sensor pixel (origin_x + x, origin_y + y); pixel centres sit at integer
// coordinates (the OpenCV convention), so a feature at local (x, y) is reported at
// (origin_x + x, origin_y + y) in full-sensor pixels.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace tweezers::tracker {

// Nearest integer, halves away from zero, as std::lround for the pixel and sample
// indices here (well inside int), but inline: lround is a library call.
inline int round_to_int(double v) noexcept {
  return static_cast<int>(v >= 0.0 ? v + 0.5 : v - 0.5);
}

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

// Asks the memory system for the rows of the box |x - cx| <= half, |y - cy| <= half
// (clipped to the image) before a refiner reads them: its reads follow rays and
// cross-sections, each waiting for its cache miss in turn; prefetched together, the
// misses overlap.
inline void prefetch_box(const ImageView& img, double cx, double cy, double half) noexcept {
  if (!(half > 0.0) || !std::isfinite(cx) || !std::isfinite(cy)) return;
  const double xa = std::max(0.0, cx - half), xb = std::min(img.width - 1.0, cx + half);
  const double ya = std::max(0.0, cy - half), yb = std::min(img.height - 1.0, cy + half);
  if (xb < xa || yb < ya) return;
  const int x0 = static_cast<int>(xa), x1 = static_cast<int>(xb);
  const int y0 = static_cast<int>(ya), y1 = static_cast<int>(yb);
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = img.data + static_cast<std::ptrdiff_t>(y) * img.stride;
    for (int x = x0; x <= x1; x += 64) __builtin_prefetch(row + x);
    __builtin_prefetch(row + x1);
  }
}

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

// Bilinear samples at (x0 + j dx, y0 + j dy), j = 0..n-1, as bilinear_inside, for callers
// that checked both ends are inside (the image is convex, so every sample is). One loop
// rather than a call per sample keeps the image's geometry in registers.
inline void sample_line_inside(const ImageView& img, double x0, double y0, double dx, double dy,
                               int n, double* out) noexcept {
  const int x_last = img.width - 2;
  const int y_last = img.height - 2;
  const std::uint8_t* data = img.data;
  const std::ptrdiff_t stride = img.stride;
  // Grey levels as doubles from a table: a load is cheaper than an int -> double conversion
  // (and its dependency-breaking zeroing), and the values and differences are the same.
  static constexpr auto kLevel = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = i;
    return t;
  }();
  double x = x0, y = y0;
  for (int j = 0; j < n; ++j, x += dx, y += dy) {
    int xi = static_cast<int>(x);
    int yi = static_cast<int>(y);
    xi = xi < x_last ? xi : x_last;
    yi = yi < y_last ? yi : y_last;
    const double fx = x - xi;
    const double fy = y - yi;
    const std::uint8_t* p = data + static_cast<std::ptrdiff_t>(yi) * stride + xi;
    const double a = kLevel[p[0]], c = kLevel[p[stride]];
    const double top = a + fx * (kLevel[p[1]] - a);
    const double bottom = c + fx * (kLevel[p[stride + 1]] - c);
    out[j] = top + fy * (bottom - top);
  }
}

}  // namespace tweezers::tracker
