#include "services/tracker/marker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tweezers::tracker {

Spot find_bright_spot(const ImageView& img, double cx, double cy, int half,
                      double threshold) noexcept {
  Spot s;
  const int x0 = std::max(0, static_cast<int>(cx) - half);
  const int x1 = std::min(img.width - 1, static_cast<int>(cx) + half);
  const int y0 = std::max(0, static_cast<int>(cy) - half);
  const int y1 = std::min(img.height - 1, static_cast<int>(cy) + half);
  double n = 0, sx = 0, sy = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (img.at(x, y) > threshold) {
        n += 1;
        sx += x;
        sy += y;
      }
    }
  }
  if (n < 3) return s;
  s.found = true;
  s.x = sx / n;
  s.y = sy / n;
  s.radius = std::sqrt(n / std::numbers::pi);
  return s;
}

}  // namespace tweezers::tracker
