// The per-cycle path (FK, Jacobian, image Jacobian, pseudo-inverse, grip analysis) must not
// allocate: this binary counts every allocation (tests/support/alloc_counter.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "model/grip.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "test_paths.hpp"
#include "tests/support/alloc_counter.hpp"

namespace tweezers::model {
namespace {

// The counter must see what it is meant to catch, or the test below proves nothing.
TEST(NoAllocation, CounterSeesEigenAndNew) {
  const tweezers::test::AllocationCounter counter;
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(8, 8);
  auto p = std::make_unique<int>(3);
  EXPECT_GE(counter.count(), 2);
  EXPECT_TRUE(std::isfinite(m.sum() + *p));
}

TEST(NoAllocation, PerCycleCallsAllocateNothing) {
  const RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  const Camera camera = Camera::from_yaml_file(test::source_path("config/camera/camera.yaml"));
  const GripModel grip{FingerSkin(1.14e6, 0.008, 0.003), TranslationalFriction{0.8, 0.6},
                       TweezersSpring(300.0, 4.0, 0.015)};
  KinematicsWorkspace ws(robot);
  const LinkIndex tip = robot.link_index("tweezers_tip");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  Eigen::Matrix3Xd jp(3, robot.num_actuated());
  Eigen::Matrix2Xd ji(2, robot.num_actuated());
  Eigen::MatrixX2d inv(robot.num_actuated(), 2);
  Eigen::Matrix<double, 3, 2> jpass;
  Eigen::Vector2d uv;
  double sink = 0.0;

  const tweezers::test::AllocationCounter counter;
  for (int step = 0; step < 1000; ++step) {
    q[1] = 1e-4 * step;
    const PassiveState passive{1e-4 * step, 0.01};
    ASSERT_TRUE(position_jacobian(robot, ws, q, passive, tip, jp));
    ASSERT_TRUE(passive_jacobian(robot, ws, q, passive, tip, jpass));
    ASSERT_TRUE(image_jacobian(camera, robot, ws, q, passive, tip, ji, &uv));
    ASSERT_TRUE(damped_pseudo_inverse(ji, 1e-3, inv));
    ASSERT_TRUE(update_all_poses(robot, ws, q, passive));
    sink += link_position(robot, ws, q, passive, tip).x();
    const ToolLoad load{0.1, 2e-3, 2e-3};
    sink += analyze_grip(grip, 3.0, load).max_moment + soft_finger_window(grip, load).lower;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace tweezers::model
