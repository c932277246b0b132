// The project's hand.urdf: the actuated order the other folders rely on, the hash, the home
// configuration in view, and the tip's reach.
#include <gtest/gtest.h>

#include "model/camera.hpp"
#include "model/fnv1a.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "test_paths.hpp"

namespace tweezers::model {
namespace {

class HandModel : public ::testing::Test {
 protected:
  RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  Camera camera = Camera::from_yaml_file(test::source_path("config/camera/camera.yaml"));
  KinematicsWorkspace ws{robot};
  LinkIndex tip = robot.link_index("tweezers_tip");
  Eigen::VectorXd home = Eigen::VectorXd::Zero(robot.num_actuated());

  Eigen::Vector3d tip_at(const Eigen::VectorXd& q, const PassiveState& p = {}) {
    return link_position(robot, ws, q, p, tip);
  }
};

TEST(Fnv1a, KnownVectors) {
  EXPECT_EQ(fnv1a_32(""), 0x811c9dc5u);
  EXPECT_EQ(fnv1a_32("a"), 0xe40c292cu);
  EXPECT_EQ(fnv1a_32("foobar"), 0xbf9cf968u);
  EXPECT_EQ(joint_names_hash({"foo", "bar"}), fnv1a_32("foo,bar"));
}

TEST_F(HandModel, ElevenActuatedJointsInDocumentOrder) {
  const std::vector<std::string> expected{
      "slider",          "wrist_pitch",       "wrist_roll",       "index_flex1",
      "index_flex2",     "thumb_left_rot",    "thumb_left_flex1", "thumb_left_flex2",
      "thumb_right_rot", "thumb_right_flex1", "thumb_right_flex2"};
  EXPECT_EQ(robot.actuated_joint_names(), expected);
  EXPECT_EQ(robot.model_hash(), joint_names_hash(expected));
  ASSERT_EQ(robot.joint_limits().size(), expected.size());
  EXPECT_EQ(robot.joint_limits()[0].type, JointType::kPrismatic);
  EXPECT_NEAR(robot.joint_limits()[0].velocity, 2.0, 1e-12);  // slider, paper
  for (std::size_t i = 1; i < expected.size(); ++i) {
    EXPECT_NEAR(robot.joint_limits()[i].velocity, 31.4, 1e-12) << expected[i];  // 300 rpm
    EXPECT_LE(robot.joint_limits()[i].lower, 0.0);
    EXPECT_GE(robot.joint_limits()[i].upper, 0.0);
  }
}

TEST_F(HandModel, PassiveJointsAndTheirLimits) {
  ASSERT_EQ(robot.passive_joints().size(), 3u);
  ASSERT_EQ(robot.passive_joint_limits().size(), 3u);
  EXPECT_EQ(robot.passive_joint_limits()[0].name, "tweezers_grip");
  EXPECT_EQ(robot.passive_joint_limits()[0].type, JointType::kRevolute);
  EXPECT_LT(robot.passive_joint_limits()[0].lower, 0.0);
  EXPECT_GT(robot.passive_joint_limits()[0].upper, 0.0);
  // Each jaw opens half of the 15 mm gap.
  EXPECT_NEAR(robot.passive_joint_limits()[1].upper / robot.passive_joints()[1].scale, 0.015,
              1e-12);
}

TEST_F(HandModel, ParentsPrecedeChildren) {
  for (int i = 1; i < robot.num_links(); ++i) EXPECT_LT(robot.link(i).parent, i);
  EXPECT_EQ(robot.link(0).name, "world");
}

TEST_F(HandModel, HomeTipIsInViewAFewCentimetresAboveTheTable) {
  const Eigen::Vector3d p = tip_at(home);
  EXPECT_GT(p.z(), 0.02);
  EXPECT_LT(p.z(), 0.06);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);  // the tweezers lie in y = 0
  EXPECT_TRUE(camera.in_view(p, 50.0));
}

TEST_F(HandModel, TweezersPointForwardAndDown) {
  const Eigen::Isometry3d t = link_pose(robot, ws, home, {}, robot.link_index("tweezers"));
  const Eigen::Vector3d along = t.linear().col(0);
  EXPECT_GT(along.x(), 0.5);
  EXPECT_LT(along.z(), -0.2);
  EXPECT_NEAR(along.y(), 0.0, 1e-12);
  // The grip axis (passive joint) is along y.
  EXPECT_NEAR(std::abs((t.linear() * robot.link(robot.link_index("tweezers")).axis).y()), 1.0,
              1e-12);
}

TEST_F(HandModel, GrainIsAbout24PixelsAtTheTipDepth) {
  const Eigen::Vector3d p = tip_at(home);
  const double radius_px = camera.intrinsics().fx * 0.005 / camera.depth(p);
  EXPECT_GT(radius_px, 20.0);
  EXPECT_LT(radius_px, 25.0);
}

TEST_F(HandModel, WristAndThumbMoveTheTipSeveralCentimetres) {
  const int pitch = *robot.find_actuated("wrist_pitch");
  const int flex = *robot.find_actuated("thumb_left_flex1");
  for (int joint : {pitch, flex}) {
    Eigen::VectorXd a = home, b = home;
    a[joint] = -0.3;
    b[joint] = 0.3;
    ASSERT_TRUE(robot.within_limits(a) && robot.within_limits(b));
    const Eigen::Vector3d d = tip_at(b) - tip_at(a);
    EXPECT_GT(std::abs(d.z()), 0.03) << robot.actuated_joint_names()[joint];
    EXPECT_GT(std::abs(d.x()), 0.03) << robot.actuated_joint_names()[joint];
  }
}

TEST_F(HandModel, PositiveGripAnglePitchesTheTipDown) {
  PassiveState down;
  down.grip_angle = 0.2;
  EXPECT_LT(tip_at(home, down).z(), tip_at(home).z() - 0.01);
}

TEST_F(HandModel, JawOpeningSeparatesTheArmTipsAlongY) {
  PassiveState open;
  open.jaw_opening = 0.015;
  const auto left = link_position(robot, ws, home, open, robot.link_index("tweezers_tip_left"));
  const auto right = link_position(robot, ws, home, open, robot.link_index("tweezers_tip_right"));
  EXPECT_NEAR((left - right).norm(), 0.015, 1e-12);
  EXPECT_NEAR(left.y() - right.y(), 0.015, 1e-12);
  EXPECT_NEAR((tip_at(home, open) - 0.5 * (left + right)).norm(), 0.0, 1e-12);
}

TEST_F(HandModel, TheUnusedFingersDoNotMoveTheTip) {
  Eigen::Matrix3Xd j(3, robot.num_actuated());
  ASSERT_TRUE(position_jacobian(robot, ws, home, {}, tip, j));
  for (const char* name : {"index_flex1", "index_flex2", "thumb_right_rot", "thumb_right_flex1",
                           "thumb_right_flex2"}) {
    EXPECT_EQ(j.col(*robot.find_actuated(name)).norm(), 0.0) << name;
  }
}

TEST_F(HandModel, ToolLinkHasARealisticMass) {
  const auto& tweezers = robot.link(robot.link_index("tweezers"));
  EXPECT_GT(tweezers.inertial.mass, 0.002);
  EXPECT_LT(tweezers.inertial.mass, 0.05);
  EXPECT_FALSE(tweezers.visuals.empty());
}

}  // namespace
}  // namespace tweezers::model
