// World-to-scene through model::Camera: positions, sizes and image velocities, and the
// rendered grain's centroid on the camera's projection of its centre.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "sim/render/from_camera.hpp"
#include "sim/render/renderer.hpp"

namespace tweezers::sim_render {
namespace {

// The side camera of docs/frames.md: x_C = x_W, y_C = -z_W, z_C = y_W, 0.5 m from y = 0.
model::Camera side_camera() {
  model::CameraIntrinsics k;
  k.fx = 2370.0;
  k.fy = 2370.0;
  k.cx = 639.5;
  k.cy = 511.5;
  k.width = 1280;
  k.height = 1024;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1, 0, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(0, 1, 0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(0.06, -0.5, 0.09);
  return model::Camera(k, pose);
}

TEST(FromCamera, GrainOnTheAxis) {
  const model::Camera camera = side_camera();
  GrainInWorld grain;
  grain.centre = Eigen::Vector3d(0.06, 0.0, 0.09);
  grain.velocity = Eigen::Vector3d(-1.1, 0.0, 0.5);
  Disc disc;
  ASSERT_TRUE(project_grain(camera, grain, disc));
  EXPECT_NEAR(disc.u, 639.5, 1e-9);
  EXPECT_NEAR(disc.v, 511.5, 1e-9);
  EXPECT_NEAR(disc.radius, 2370.0 * 0.005 / std::sqrt(0.25 - 0.005 * 0.005), 1e-9);
  EXPECT_NEAR(disc.du, -1.1 * 2370.0 / 0.5, 1e-6);  // x_W -> +u
  EXPECT_NEAR(disc.dv, -0.5 * 2370.0 / 0.5, 1e-6);  // z_W up -> v down
  EXPECT_FALSE(disc.enabled);                       // left to the caller
}

TEST(FromCamera, RenderedGrainCentroidIsTheProjectedCentre) {
  const model::Camera camera = side_camera();
  SensorConfig sensor;
  Renderer renderer(sensor);
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(kMaxWidth) * kMaxHeight);
  for (const Eigen::Vector3d& centre :
       {Eigen::Vector3d(0.0312, 0.004, 0.0731), Eigen::Vector3d(0.1407, -0.003, 0.0123)}) {
    Scene scene;
    scene.disc.enabled = true;
    ASSERT_TRUE(project_grain(camera, {centre, Eigen::Vector3d::Zero(), 0.005}, scene.disc));
    renderer.render(scene, frame);
    const Eigen::Vector2d truth = camera.project(centre);
    double mass = 0.0;
    double su = 0.0;
    double sv = 0.0;
    const int r = static_cast<int>(scene.disc.radius) + 3;
    for (int y = static_cast<int>(truth.y()) - r; y <= static_cast<int>(truth.y()) + r; ++y) {
      for (int x = static_cast<int>(truth.x()) - r; x <= static_cast<int>(truth.x()) + r; ++x) {
        const double w = frame[static_cast<std::size_t>(y * kMaxWidth + x)] - 90.0;
        mass += w;
        su += w * x;
        sv += w * y;
      }
    }
    EXPECT_NEAR(su / mass, truth.x(), 0.05);
    EXPECT_NEAR(sv / mass, truth.y(), 0.05);
  }
}

TEST(FromCamera, TweezersTipIsTheProjectedTipAndSizesScaleWithDepth) {
  const model::Camera camera = side_camera();
  TweezersInWorld tw;
  tw.tip = Eigen::Vector3d(0.0, 0.0, 0.035);
  tw.grip = Eigen::Vector3d(-0.09, 0.01, 0.08);
  tw.tip_velocity = Eigen::Vector3d(0.5, 0.0, 0.0);
  Tweezers out;
  ASSERT_TRUE(project_tweezers(camera, tw, out));
  const Eigen::Vector2d tip = camera.project(tw.tip);
  EXPECT_DOUBLE_EQ(out.tip_u, tip.x());
  EXPECT_DOUBLE_EQ(out.tip_v, tip.y());
  EXPECT_NEAR(out.tip_half_width, 2370.0 * tw.tip_half_width / 0.5, 1e-9);
  EXPECT_NEAR(out.grip_half_width, 2370.0 * tw.grip_half_width / 0.51, 1e-9);
  EXPECT_NEAR(out.tip_du, 0.5 * 2370.0 / 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(out.grip_du, 0.0);
  out.enabled = true;
  Scene scene;
  scene.tweezers = out;
  EXPECT_EQ(check_scene(scene, SensorConfig{}), "");
}

TEST(FromCamera, RefusesPointsItCannotProject) {
  const model::Camera camera = side_camera();
  Disc disc;
  disc.u = 12.0;
  EXPECT_FALSE(project_grain(camera, {Eigen::Vector3d(0.06, -0.6, 0.09)}, disc));  // behind
  EXPECT_DOUBLE_EQ(disc.u, 12.0);
  TableEdge table;
  EXPECT_TRUE(project_table_edge(camera, {-0.1, 0.0, 0.0}, {0.2, 0.0, 0.0}, table));
  EXPECT_NEAR(table.v0, 511.5 + 0.09 * 2370.0 / 0.5, 1e-9);
  EXPECT_FALSE(project_table_edge(camera, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.1}, table));  // vertical
}

}  // namespace
}  // namespace tweezers::sim_render
