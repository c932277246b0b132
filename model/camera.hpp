#pragma once
// The pinhole camera of docs/frames.md: xi = f(x) of Sec. III-B, its Jacobian df/dx, and
// the inverse the renderer needs. No lens distortion: the paper's servo is image-based and
// robust to calibration error, and the sim renders with the same model it is tracked with.
//
// Frames: world W, camera C (x_C right = u, y_C down = v, z_C optical axis). The pose is
// world_from_camera (T_WC). u = fx x_C / z_C + cx, v = fy y_C / z_C + cy, in full-sensor
// pixels.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace tweezers::common {
class ConfigMap;
}

namespace tweezers::model {

struct CameraIntrinsics {
  double fx = 0.0;  // [px]
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  int width = 0;  // [px]
  int height = 0;
};

class Camera {
 public:
  // Throws ModelError unless fx, fy > 0, width, height > 0, the rotation is orthonormal
  // with det +1 and the principal point lies on the sensor.
  Camera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& world_from_camera);

  // config/camera/camera.yaml:
  //   width: 1280  height: 1024  fx: ..  fy: ..  cx: ..  cy: ..
  //   position: [x, y, z]          # camera centre in W [m]
  //   rpy_deg: [roll, pitch, yaw]  # R_WC = Rz(yaw) Ry(pitch) Rx(roll) (URDF convention)
  //   min_depth: 0.05              # optional; points nearer than this are not projected
  // Errors are ConfigError or ModelError naming file, line and key.
  static Camera from_yaml_file(const std::string& path);
  // Reads the keys above from map and calls map.finish().
  static Camera from_config(const common::ConfigMap& map);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const Eigen::Isometry3d& world_from_camera() const { return world_from_camera_; }
  double min_depth() const { return min_depth_; }

  Eigen::Vector3d to_camera(const Eigen::Vector3d& world) const noexcept;
  // Depth along the optical axis (z_C) of a world point.
  double depth(const Eigen::Vector3d& world) const noexcept;

  // (u, v) of a world point; false (uv untouched) when it lies nearer than min_depth or
  // behind the camera.
  bool project(const Eigen::Vector3d& world, Eigen::Vector2d& uv) const noexcept;
  // As above, NaN when it cannot be projected.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const noexcept;
  // df/dx at a world point (2 x 3, px/m); NaN when it cannot be projected.
  Eigen::Matrix<double, 2, 3> projection_jacobian(const Eigen::Vector3d& world) const noexcept;

  // Inside the sensor, at least margin_px from every edge.
  bool in_view(const Eigen::Vector2d& uv, double margin_px = 0.0) const noexcept;
  bool in_view(const Eigen::Vector3d& world, double margin_px = 0.0) const noexcept;

  // The world point seen at pixel uv at depth z_C.
  Eigen::Vector3d back_project(const Eigen::Vector2d& uv, double depth) const noexcept;
  // Unit direction (world) of the ray through uv, from the camera centre.
  Eigen::Vector3d ray(const Eigen::Vector2d& uv) const noexcept;
  Eigen::Vector3d centre() const noexcept { return world_from_camera_.translation(); }

 private:
  CameraIntrinsics intrinsics_;
  Eigen::Isometry3d world_from_camera_;
  Eigen::Isometry3d camera_from_world_;
  double min_depth_ = 0.01;
};

}  // namespace tweezers::model
