#include "sim/render/from_camera.hpp"

#include <cmath>

namespace tweezers::sim_render {
namespace {

Eigen::Vector2d image_velocity(const model::Camera& camera, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& velocity) {
  return camera.projection_jacobian(point) * velocity;
}

}  // namespace

bool project_grain(const model::Camera& camera, const GrainInWorld& grain, Disc& disc) noexcept {
  Eigen::Vector2d uv;
  if (!camera.project(grain.centre, uv)) return false;
  const double distance = (grain.centre - camera.centre()).norm();
  if (!(distance > grain.radius)) return false;
  const Eigen::Vector2d duv = image_velocity(camera, grain.centre, grain.velocity);
  if (!duv.allFinite()) return false;
  disc.u = uv.x();
  disc.v = uv.y();
  disc.radius = camera.intrinsics().fx * grain.radius /
                std::sqrt(distance * distance - grain.radius * grain.radius);
  disc.du = duv.x();
  disc.dv = duv.y();
  return true;
}

bool project_tweezers(const model::Camera& camera, const TweezersInWorld& tw,
                      Tweezers& out) noexcept {
  Eigen::Vector2d tip;
  Eigen::Vector2d grip;
  if (!camera.project(tw.tip, tip) || !camera.project(tw.grip, grip)) return false;
  const Eigen::Vector2d tip_v = image_velocity(camera, tw.tip, tw.tip_velocity);
  const Eigen::Vector2d grip_v = image_velocity(camera, tw.grip, tw.grip_velocity);
  if (!tip_v.allFinite() || !grip_v.allFinite()) return false;
  const double fx = camera.intrinsics().fx;
  const double tip_scale = fx / camera.depth(tw.tip);
  const double grip_scale = fx / camera.depth(tw.grip);
  out.tip_u = tip.x();
  out.tip_v = tip.y();
  out.grip_u = grip.x();
  out.grip_v = grip.y();
  out.tip_du = tip_v.x();
  out.tip_dv = tip_v.y();
  out.grip_du = grip_v.x();
  out.grip_dv = grip_v.y();
  out.grip_half_width = tw.grip_half_width * grip_scale;
  out.tip_half_width = tw.tip_half_width * tip_scale;
  out.point_length = tw.point_length * tip_scale;
  return true;
}

bool project_table_edge(const model::Camera& camera, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, TableEdge& out) noexcept {
  Eigen::Vector2d ua;
  Eigen::Vector2d ub;
  if (!camera.project(a, ua) || !camera.project(b, ub)) return false;
  if (!(std::abs(ub.x() - ua.x()) > 1e-6)) return false;
  out.u0 = ua.x();
  out.v0 = ua.y();
  out.u1 = ub.x();
  out.v1 = ub.y();
  return true;
}

}  // namespace tweezers::sim_render
