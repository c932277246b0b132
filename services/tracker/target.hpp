#pragma once
// Sub-pixel measurement of the target disc: radial searches from a predicted centre find
// the disc's edge where the local profile crosses half-way between the inside and the
// outside levels, and a robust circle fit gives centre and radius. Edges are used rather
// than intensity moments because the disc is shaded: its brightness centroid leans toward
// the light, its silhouette does not. Rays that meet the tweezers (dark outside) are
// dropped, so a partly occluded disc is still measured.
#include <memory>
#include <vector>

#include "services/tracker/config.hpp"
#include "services/tracker/image.hpp"

namespace tweezers::tracker {

struct TargetMeasurement {
  bool valid = false;
  double x = 0.0;  // local pixel coordinates
  double y = 0.0;
  double radius = 0.0;
  double quality = 0.0;  // inlier fraction discounted by the fit residual
  double rms = 0.0;      // radial residual of the edge points [px]
  int inliers = 0;
  double background = 0.0;  // mean level just outside the edge, over the rays kept
};

class TargetRefiner {
 public:
  TargetRefiner(const TargetConfig& config, double bright_delta);

  // (x0, y0, r0): predicted centre and radius in local pixels; background: grey level
  // around the disc. predicted: (x0, y0, r0) come from tracking (good to a pixel or so),
  // not from the coarse acquisition scan.
  void measure(const ImageView& img, double x0, double y0, double r0, double background,
               bool predicted, TargetMeasurement& out) noexcept;
  // The disc's motion over the exposure [px] (from the track's velocity; 0: none known).
  void set_blur(double bx, double by) noexcept {
    blur_x_ = bx;
    blur_y_ = by;
  }

 private:
  // Centre and radius from full-resolution chords through a coarse centre (acquisition);
  // false when the chords do not describe one disc.
  bool centre_on_chords(const ImageView& img, double x0, double y0, double background, double& cx,
                        double& cy, double& r) const noexcept;
  // One round of radial edge searches; returns the number of edge points found.
  int search(const ImageView& img, double cx, double cy, double r, double range, double step,
             double background, bool local_threshold) noexcept;

  TargetConfig config_;
  double bright_delta_;
  double blur_x_ = 0.0, blur_y_ = 0.0;
  std::vector<double> cos_, sin_;
  std::vector<double> profile_;
  std::vector<double> ex_, ey_, residual_, outside_;
  std::unique_ptr<bool[]> use_;
};

}  // namespace tweezers::tracker
