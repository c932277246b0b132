#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "services/servo/jaw_aim.hpp"

namespace tweezers::servo {
namespace {

const model::Camera& camera() {
  static const model::Camera c = model::Camera::from_yaml_file(
      std::string(TWEEZERS_SOURCE_DIR_FALLBACK) + "/config/camera/camera.yaml");
  return c;
}

// Jaws pitched the given angle down toward the tips (+x), in the x-z plane.
Eigen::Vector3d jaws(double pitch_rad) {
  return {std::cos(pitch_rad), 0.0, -std::sin(pitch_rad)};
}

TEST(TouchdownAim, PutsTheTipOnTheTableAndTheJawLineAtTheGrain) {
  const TouchdownAim aim{
      .grain_radius_m = 0.005, .touch_depth_m = 0.0002, .below_centre_m = 0.001, .max_m = 0.012};
  const Eigen::Vector3d axis = jaws(std::numbers::pi / 6.0);
  const double s = touchdown_jaw_point(axis, aim);
  EXPECT_NEAR(s, (0.005 + 0.0002 - 0.001) / 0.5, 1e-12);
  // The tip point where that aim puts it, for a grain resting on the table: its depth
  // under the table, and the jaw point below_centre under the grain's centre.
  const Eigen::Vector3d grain(0.1, 0.0, 0.005);
  const Eigen::Vector3d tip = grain - Eigen::Vector3d(0.0, 0.0, aim.below_centre_m) + s * axis;
  EXPECT_NEAR(tip.z(), -aim.touch_depth_m, 1e-12);
  // The offset the servo adds to the grain's image point is where the tip point projects.
  const ImageOffset o = touchdown_offset(camera(), tip, axis, s, aim.below_centre_m);
  const Eigen::Vector2d g = camera().project(grain), t = camera().project(tip);
  EXPECT_NEAR(g.x() + o.du, t.x(), 1e-6);
  EXPECT_NEAR(g.y() + o.dv, t.y(), 1e-6);
  EXPECT_GT(o.dv, 0.0);  // below the grain in the image (v grows downward)
}

TEST(TouchdownAim, ShallowJawsStopAtTheReachAndLevelOnesAimNowhere) {
  const TouchdownAim aim{.grain_radius_m = 0.005, .max_m = 0.012};
  EXPECT_DOUBLE_EQ(touchdown_jaw_point(jaws(0.1), aim), 0.012);
  EXPECT_EQ(touchdown_jaw_point(jaws(0.0), aim), 0.0);
  EXPECT_EQ(touchdown_jaw_point(jaws(-0.3), aim), 0.0);  // tips up
  EXPECT_EQ(touchdown_jaw_point(jaws(0.5),
                                {.grain_radius_m = 0.001, .below_centre_m = 0.002, .max_m = 0.012}),
            0.0);
}

TEST(JawOffset, IsTheTipMinusThePointBehindIt) {
  const Eigen::Vector3d tip(0.05, 0.0, 0.02), axis = jaws(0.4);
  const ImageOffset o = jaw_offset(camera(), tip, axis, 0.002);
  const Eigen::Vector2d a = camera().project(tip);
  const Eigen::Vector2d b = camera().project(Eigen::Vector3d(tip - 0.002 * axis));
  EXPECT_NEAR(o.du, a.x() - b.x(), 1e-9);
  EXPECT_NEAR(o.dv, a.y() - b.y(), 1e-9);
  const ImageOffset none = jaw_offset(camera(), tip, axis, 0.0);
  EXPECT_EQ(none.du, 0.0);
  EXPECT_EQ(none.dv, 0.0);
}

}  // namespace
}  // namespace tweezers::servo
