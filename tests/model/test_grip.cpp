// The grip analysis shared by servo and sim: the load at the passive joint, the force
// windows for point and soft-finger contact, the tweezers spring, tweezers.yaml.
#include <gtest/gtest.h>

#include "common/config.hpp"
#include "model/grip.hpp"
#include "model/model_error.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "test_paths.hpp"

namespace tweezers::model {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);
const Eigen::Vector3d kAxis = Eigen::Vector3d::UnitY();

ToolInertia rod() {
  return ToolInertia{0.012, Eigen::Vector3d(0.03, 0.0, 0.0), 2.5e-5};
}

TEST(PassiveJointLoad, GravityOnAHorizontalTool) {
  const ToolLoad load =
      passive_joint_load(rod(), Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d::Zero(), 0.0,
                         kGravity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double weight = 0.012 * 9.81;
  EXPECT_NEAR(load.tangential_force, weight, 1e-12);
  EXPECT_NEAR(load.normal_moment, weight * 0.03, 1e-12);
  // Gravity pitches the tip down (+y turn), so the fingers must push back about -y.
  EXPECT_NEAR(load.signed_moment, -weight * 0.03, 1e-12);
}

TEST(PassiveJointLoad, TiltShortensTheLever) {
  Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
  tilted.rotate(Eigen::AngleAxisd(M_PI / 6.0, kAxis));
  const ToolLoad load =
      passive_joint_load(rod(), tilted, kAxis, Eigen::Vector3d::Zero(), 0.0, kGravity,
                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(load.normal_moment, 0.012 * 9.81 * 0.03 * std::cos(M_PI / 6.0), 1e-12);
}

TEST(PassiveJointLoad, UpwardAccelerationAddsToGravity) {
  const ToolLoad still =
      passive_joint_load(rod(), Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d::Zero(), 0.0,
                         kGravity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const ToolLoad rising =
      passive_joint_load(rod(), Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d(0, 0, 9.81),
                         0.0, kGravity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(rising.normal_moment, 2.0 * still.normal_moment, 1e-12);
  EXPECT_NEAR(rising.tangential_force, 2.0 * still.tangential_force, 1e-12);
}

TEST(PassiveJointLoad, TableReactionAtTheTipCanCancelTheMoment) {
  // Tip 0.09 m ahead: an upward reaction of m g 0.03 / 0.09 balances the weight's moment.
  const double weight = 0.012 * 9.81;
  const ToolLoad load = passive_joint_load(
      rod(), Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d::Zero(), 0.0, kGravity,
      Eigen::Vector3d(0, 0, weight * 0.03 / 0.09), Eigen::Vector3d(0.09, 0.0, 0.0));
  EXPECT_NEAR(load.normal_moment, 0.0, 1e-12);
  EXPECT_NEAR(load.tangential_force, weight * (1.0 - 1.0 / 3.0), 1e-12);
}

TEST(PassiveJointLoad, AngularAccelerationNeedsMoment) {
  const ToolLoad load =
      passive_joint_load(rod(), Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d::Zero(), 10.0,
                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(load.signed_moment, 2.5e-5 * 10.0, 1e-15);
}

class Grip : public ::testing::Test {
 protected:
  GripModel grip{FingerSkin(1.14e6, 0.008, 0.003), TranslationalFriction{0.8, 0.6},
                 TweezersSpring(300.0, 4.0, 0.015)};
  ToolLoad load{0.12, 3e-3, -3e-3};
};

TEST_F(Grip, TurningForceIsWhereTheHeldMomentReachesTheLoad) {
  const double f = turning_force(grip.skin, grip.friction.mu_ts, load.normal_moment);
  ASSERT_TRUE(std::isfinite(f));
  EXPECT_NEAR(grip.skin.max_moment(f, grip.friction.mu_ts), load.normal_moment, 1e-9);
  EXPECT_EQ(turning_force(grip.skin, 0.8, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(turning_force(grip.skin, 0.8, 1e3)));  // no skin holds 1 kN m
}

TEST_F(Grip, WindowsSelectTheStates) {
  const ForceWindow point = point_contact_window(grip, load);
  const ForceWindow soft = soft_finger_window(grip, load);
  ASSERT_TRUE(point.exists);
  ASSERT_TRUE(soft.exists);
  EXPECT_NEAR(point.lower, load.tangential_force / grip.friction.mu_ts, 1e-12);
  EXPECT_NEAR(point.upper, soft.lower, 1e-12);
  EXPECT_EQ(analyze_grip(grip, 0.5 * (point.lower + point.upper), load).state,
            ContactState::kPoint);
  EXPECT_EQ(analyze_grip(grip, soft.lower * 1.01, load).state, ContactState::kSoftFinger);
  EXPECT_EQ(analyze_grip(grip, point.upper * 0.99, load).state, ContactState::kPoint);
  EXPECT_EQ(analyze_grip(grip, point.lower * 0.99, load).state, ContactState::kSliding);
}

TEST_F(Grip, AnalysisReportsTheSkinAndTheSpring) {
  const GripAnalysis a = analyze_grip(grip, 3.0, load);
  ASSERT_TRUE(a.valid);
  EXPECT_NEAR(grip.skin.normal_force(a.deformation), 3.0, 1e-9);
  EXPECT_NEAR(a.max_tangential, 0.8 * 3.0, 1e-12);
  EXPECT_NEAR(a.max_moment, a.mu_rs * 3.0, 1e-15);
  EXPECT_LT(a.mu_rd, a.mu_rs);
  EXPECT_DOUBLE_EQ(a.tip_opening, 0.015);  // below the preload the tips stay open
  EXPECT_FALSE(analyze_grip(grip, -1.0, load).valid);
  EXPECT_FALSE(analyze_grip(grip, 2.0 * grip.skin.max_force(), load).valid);
}

TEST_F(Grip, NoPointContactWhenTheToolSlidesFirst) {
  const ToolLoad heavy{10.0, 1e-4, 1e-4};  // a large force and a small moment
  EXPECT_FALSE(point_contact_window(grip, heavy).exists);
  EXPECT_TRUE(soft_finger_window(grip, heavy).exists);
}

TEST(Spring, OpeningFollowsThePreloadAndStiffness) {
  const TweezersSpring s(300.0, 4.0, 0.015);
  EXPECT_DOUBLE_EQ(s.closed_force(), 8.5);
  EXPECT_DOUBLE_EQ(s.opening(0.0), 0.015);
  EXPECT_DOUBLE_EQ(s.opening(-1.0), 0.015);
  EXPECT_DOUBLE_EQ(s.opening(4.0), 0.015);
  EXPECT_NEAR(s.opening(5.5), 0.010, 1e-15);
  EXPECT_DOUBLE_EQ(s.opening(8.5), 0.0);
  EXPECT_DOUBLE_EQ(s.opening(20.0), 0.0);
  EXPECT_NEAR(s.squeeze_for_opening(0.010), 5.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.squeeze_for_opening(1.0), 4.0);
  EXPECT_DOUBLE_EQ(s.squeeze_for_opening(-1.0), 8.5);
  EXPECT_THROW(TweezersSpring(0.0, 4.0, 0.015), ModelError);
  EXPECT_THROW(TweezersSpring(300.0, -1.0, 0.015), ModelError);
  EXPECT_THROW(TweezersSpring(300.0, 4.0, 0.0), ModelError);
}

std::string grip_refusal(const std::string& yaml) {
  try {
    grip_model_from_config(common::ConfigMap::load_string(yaml, "tw.yaml"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const std::string kGood =
    "skin: {shore_a: 30, radius: 0.008, thickness: 0.003}\n"
    "friction: {mu_ts: 0.8, mu_td: 0.6}\n"
    "spring: {stiffness: 300, preload: 4, max_opening: 0.015}\n";

TEST(ToolParams, ProjectFileLoadsAndMatchesItsComments) {
  const GripModel g = grip_model_from_yaml_file(test::source_path("config/robot/tweezers.yaml"));
  EXPECT_NEAR(g.skin.youngs_modulus(), youngs_modulus_from_shore_a(30.0), 1e-6);
  EXPECT_DOUBLE_EQ(g.spring.closed_force(), 10.75);  // 7 N + 250 N/m x 15 mm
  // The soft-finger window under the tweezers' own weight opens below the preload, so the
  // tips stay open while the grip holds them (the file's reason for the preload).
  const RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  const ToolInertia tool = tool_inertia(robot);
  const ToolLoad load =
      passive_joint_load(tool, Eigen::Isometry3d::Identity(), kAxis, Eigen::Vector3d::Zero(), 0.0,
                         kGravity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const ForceWindow soft = soft_finger_window(g, load);
  ASSERT_TRUE(soft.exists);
  EXPECT_LT(soft.lower, g.spring.preload());
  EXPECT_LT(g.spring.closed_force(), 12.0);  // the fingers' output (paper, Sec. IV-A)
}

TEST(ToolParams, Refusals) {
  EXPECT_EQ(grip_refusal(kGood), "");
  auto with = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(grip_refusal(with(kGood, "shore_a: 30", "shore_a: 30, youngs_modulus: 1e6"))
                .find("exactly one"),
            std::string::npos);
  EXPECT_NE(grip_refusal(with(kGood, "radius: 0.008", "radius: 0.002")).find("Eq. 6"),
            std::string::npos);
  EXPECT_NE(grip_refusal(with(kGood, "shore_a: 30", "shore_a: 99")).find("shore_a"),
            std::string::npos);
  EXPECT_NE(grip_refusal(with(kGood, "mu_td: 0.6", "mu_td: 0.9")).find("mu_td"), std::string::npos);
  EXPECT_NE(grip_refusal(with(kGood, "preload: 4", "preload: 4, colour: red")).find("colour"),
            std::string::npos);
  EXPECT_NE(grip_refusal("skin: {shore_a: 30, radius: 0.008, thickness: 0.003}\n"
                         "friction: {mu_ts: 0.8, mu_td: 0.6}\n")
                .find("spring"),
            std::string::npos);
}

TEST(ToolParams, ToolInertiaFromTheUrdf) {
  const RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  const ToolInertia tool = tool_inertia(robot);
  EXPECT_NEAR(tool.mass, 0.012, 1e-12);
  EXPECT_NEAR(tool.com.x(), 0.03, 1e-12);
  EXPECT_NEAR(tool.inertia_about_axis, 1.44e-5 + 0.012 * 0.03 * 0.03, 1e-12);
  EXPECT_THROW(tool_inertia(robot, "no_link"), ModelError);
  EXPECT_THROW(tool_inertia(robot, "tweezers_tip"), ModelError);  // massless
}

}  // namespace
}  // namespace tweezers::model
