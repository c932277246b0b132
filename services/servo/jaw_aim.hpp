#pragma once
// Where on the jaws the grain is aimed, as an image offset added to the grain's image
// point: the servo drives the tip point to grain + offset, which puts the jaw point
// (behind the tip point along the jaws) on the grain. Plain geometry, no state.
#include <Eigen/Core>

#include "model/camera.hpp"

namespace tweezers::servo {

struct ImageOffset {
  double du = 0.0;
  double dv = 0.0;
};

// Image position of the tip point minus that of the point behind_m back from it along
// jaw_axis (the tool's x axis, pointing to the tips). Zero when either does not project.
ImageOffset jaw_offset(const model::Camera& camera, const Eigen::Vector3d& tip,
                       const Eigen::Vector3d& jaw_axis, double behind_m) noexcept;

// Plane touchdown (Sec. III-A, Fig. 9): the tips rest on the table while they close on
// the grain. The aim: the tip point touch_depth_m below the table's surface (z = 0) and
// the jaw line below_centre_m under the grain's centre (which rests on the table, its
// radius up), so the grain is between the jaws. The jaw line is there this far behind
// the tip point: (radius + depth - below) / sin(pitch), the pitch being the jaws' slope
// down to the tips; at most max_m (the jaws that hold the grain: a shallower slope
// leaves the tips above the table). 0 when the jaws do not slope down.
struct TouchdownAim {
  double grain_radius_m = 0.0;
  double touch_depth_m = 0.0;
  double below_centre_m = 0.0;
  double max_m = 0.0;
};
double touchdown_jaw_point(const Eigen::Vector3d& jaw_axis, const TouchdownAim& aim) noexcept;

// The tip point's image offset from the grain's centre at that aim: the jaw point
// behind_m back along jaw_axis, below_centre_m under the grain's centre (world z up).
ImageOffset touchdown_offset(const model::Camera& camera, const Eigen::Vector3d& tip,
                             const Eigen::Vector3d& jaw_axis, double behind_m,
                             double below_centre_m) noexcept;

}  // namespace tweezers::servo
