#include "services/servo/jaw_aim.hpp"

#include <algorithm>

namespace tweezers::servo {

ImageOffset jaw_offset(const model::Camera& camera, const Eigen::Vector3d& tip,
                       const Eigen::Vector3d& jaw_axis, double behind_m) noexcept {
  if (behind_m <= 0.0) return {};
  const Eigen::Vector2d a = camera.project(tip);
  const Eigen::Vector2d b = camera.project(Eigen::Vector3d(tip - behind_m * jaw_axis));
  if (!a.allFinite() || !b.allFinite()) return {};
  return {a.x() - b.x(), a.y() - b.y()};
}

double touchdown_jaw_point(const Eigen::Vector3d& jaw_axis, const TouchdownAim& aim) noexcept {
  // The world's z is up (docs/frames.md): jaws sloping down to the tips have axis z < 0.
  const double slope = -jaw_axis.normalized().z();
  const double rise = aim.grain_radius_m + aim.touch_depth_m - aim.below_centre_m;
  if (!(slope > 0.0) || !(rise > 0.0)) return 0.0;
  return std::min(rise / slope, aim.max_m);
}

ImageOffset touchdown_offset(const model::Camera& camera, const Eigen::Vector3d& tip,
                             const Eigen::Vector3d& jaw_axis, double behind_m,
                             double below_centre_m) noexcept {
  const Eigen::Vector3d centre =
      tip - behind_m * jaw_axis + Eigen::Vector3d(0.0, 0.0, below_centre_m);
  const Eigen::Vector2d a = camera.project(tip);
  const Eigen::Vector2d b = camera.project(centre);
  if (!a.allFinite() || !b.allFinite()) return {};
  return {a.x() - b.x(), a.y() - b.y()};
}

}  // namespace tweezers::servo
