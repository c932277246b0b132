#pragma once
// The bridge from world state to the renderer's image-space scene, through model/'s
// camera (the only projection in the project), so the sim fills a Scene in one call per
// primitive. Library tweezers::sim_render_camera (tweezers::sim_render stays free of
// model/ so trackers' tests can link it alone).
#include <Eigen/Core>

#include "model/camera.hpp"
#include "sim/render/scene.hpp"

namespace tweezers::sim_render {

// The grain in the world frame at the start of the exposure [m, m/s].
struct GrainInWorld {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double radius = 0.005;
};

// The tweezers' silhouette in the world frame [m, m/s]: the `tweezers_tip` point, a point
// on the centre line at the grip end, and the outline's sizes (see Tweezers in scene.hpp).
struct TweezersInWorld {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_velocity = Eigen::Vector3d::Zero();
  double grip_half_width = 0.004;
  double tip_half_width = 0.0006;
  double point_length = 0.0015;
};

// Sets disc.u, v (the projected centre), radius (the sphere's apparent radius seen from
// its distance d: fx r / sqrt(d^2 - r^2)) and du, dv (df/dx times the velocity); leaves
// `enabled` and the shading alone. False, disc untouched, when the centre cannot be
// projected (nearer than the camera's min_depth, or the camera is inside the sphere).
// The true silhouette of an off-axis sphere is a slightly elongated ellipse (about 1 /
// cos of the off-axis angle along the radial direction); the renderer draws a disc.
bool project_grain(const model::Camera& camera, const GrainInWorld& grain, Disc& disc) noexcept;

// Sets the tip, grip, their image velocities and the sizes (metres to pixels at the depth
// of the end they belong to); leaves `enabled` and `grey` alone. False, tweezers untouched,
// when the tip or the grip point cannot be projected.
bool project_tweezers(const model::Camera& camera, const TweezersInWorld& tweezers,
                      Tweezers& out) noexcept;

// The table seen edge-on: the image line through two world points of its front edge
// (e.g. (x0, y_front, 0) and (x1, y_front, 0)); leaves `enabled` alone. False when a
// point cannot be projected or the line is vertical in the image.
bool project_table_edge(const model::Camera& camera, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, TableEdge& out) noexcept;

}  // namespace tweezers::sim_render
