#pragma once
// The coarse find of a small bright marker in a window: the centroid and equivalent
// radius of the pixels above a threshold, for the circle fit to refine.
#include "services/tracker/image.hpp"

namespace tweezers::tracker {

struct Spot {
  bool found = false;
  double x = 0.0;  // local pixels
  double y = 0.0;
  double radius = 0.0;
};

// Pixels brighter than threshold within +-half px of (cx, cy), clipped to the image.
Spot find_bright_spot(const ImageView& img, double cx, double cy, int half,
                      double threshold) noexcept;

}  // namespace tweezers::tracker
