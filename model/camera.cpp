#include "model/camera.hpp"

#include <cmath>
#include <limits>

#include "common/config.hpp"
#include "model/model_error.hpp"

namespace tweezers::model {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

Camera::Camera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& world_from_camera)
    : intrinsics_(intrinsics), world_from_camera_(world_from_camera) {
  const auto& k = intrinsics_;
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    throw ModelError("camera: focal lengths fx, fy must be finite and > 0");
  }
  if (k.width <= 0 || k.height <= 0) throw ModelError("camera: width and height must be > 0");
  if (!(k.cx >= 0.0 && k.cx < k.width && k.cy >= 0.0 && k.cy < k.height)) {
    throw ModelError("camera: principal point (cx, cy) must lie on the sensor");
  }
  const Eigen::Matrix3d r = world_from_camera_.linear();
  if (!world_from_camera_.matrix().allFinite() ||
      !(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-9) || r.determinant() < 0.0) {
    throw ModelError("camera: pose rotation is not a proper rotation");
  }
  camera_from_world_ = world_from_camera_.inverse(Eigen::Isometry);
}

Camera Camera::from_yaml_file(const std::string& path) {
  return from_config(common::ConfigMap::load_file(path));
}

Camera Camera::from_config(const common::ConfigMap& map) {
  const common::Bounds positive{.min = 0.0, .min_exclusive = true};
  CameraIntrinsics k;
  k.width = static_cast<int>(map.integer("width", {.min = 1, .max = 65535}));
  k.height = static_cast<int>(map.integer("height", {.min = 1, .max = 65535}));
  k.fx = map.number("fx", positive);
  k.fy = map.number("fy", positive);
  k.cx = map.number("cx", {.min = 0.0, .max = static_cast<double>(k.width), .max_exclusive = true});
  k.cy =
      map.number("cy", {.min = 0.0, .max = static_cast<double>(k.height), .max_exclusive = true});
  const auto position = map.numbers("position", 3);
  const auto rpy = map.numbers("rpy_deg", 3, {.min = -360.0, .max = 360.0});
  const double min_depth = map.number_or("min_depth", 0.01, positive);
  map.finish();
  constexpr double kDeg = M_PI / 180.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(rpy[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(rpy[1] * kDeg, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(rpy[0] * kDeg, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
  try {
    Camera camera(k, pose);
    camera.min_depth_ = min_depth;
    return camera;
  } catch (const ModelError& e) {
    map.fail("", e.what());
  }
}

Eigen::Vector3d Camera::to_camera(const Eigen::Vector3d& world) const noexcept {
  return camera_from_world_ * world;
}

double Camera::depth(const Eigen::Vector3d& world) const noexcept {
  return to_camera(world).z();
}

bool Camera::project(const Eigen::Vector3d& world, Eigen::Vector2d& uv) const noexcept {
  const Eigen::Vector3d p = to_camera(world);
  if (!(p.z() >= min_depth_)) return false;
  uv = Eigen::Vector2d(intrinsics_.fx * p.x() / p.z() + intrinsics_.cx,
                       intrinsics_.fy * p.y() / p.z() + intrinsics_.cy);
  return true;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world) const noexcept {
  Eigen::Vector2d uv(kNaN, kNaN);
  project(world, uv);
  return uv;
}

Eigen::Matrix<double, 2, 3> Camera::projection_jacobian(
    const Eigen::Vector3d& world) const noexcept {
  const Eigen::Vector3d p = to_camera(world);
  Eigen::Matrix<double, 2, 3> j;
  if (!(p.z() >= min_depth_)) {
    j.setConstant(kNaN);
    return j;
  }
  const double iz = 1.0 / p.z();
  Eigen::Matrix<double, 2, 3> d_camera;
  d_camera << intrinsics_.fx * iz, 0.0, -intrinsics_.fx * p.x() * iz * iz,  //
      0.0, intrinsics_.fy * iz, -intrinsics_.fy * p.y() * iz * iz;
  j.noalias() = d_camera * camera_from_world_.linear();
  return j;
}

bool Camera::in_view(const Eigen::Vector2d& uv, double margin_px) const noexcept {
  return uv.x() >= margin_px && uv.x() < intrinsics_.width - margin_px && uv.y() >= margin_px &&
         uv.y() < intrinsics_.height - margin_px;
}

bool Camera::in_view(const Eigen::Vector3d& world, double margin_px) const noexcept {
  Eigen::Vector2d uv;
  return project(world, uv) && in_view(uv, margin_px);
}

Eigen::Vector3d Camera::back_project(const Eigen::Vector2d& uv, double z) const noexcept {
  const Eigen::Vector3d p(z * (uv.x() - intrinsics_.cx) / intrinsics_.fx,
                          z * (uv.y() - intrinsics_.cy) / intrinsics_.fy, z);
  return world_from_camera_ * p;
}

Eigen::Vector3d Camera::ray(const Eigen::Vector2d& uv) const noexcept {
  const Eigen::Vector3d d((uv.x() - intrinsics_.cx) / intrinsics_.fx,
                          (uv.y() - intrinsics_.cy) / intrinsics_.fy, 1.0);
  return (world_from_camera_.linear() * d).normalized();
}

}  // namespace tweezers::model
