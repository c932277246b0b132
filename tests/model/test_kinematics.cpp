// Forward kinematics and Jacobians against finite differences at random configurations,
// and the per-cycle calls' refusals of wrong sizes.
#include <gtest/gtest.h>

#include <random>

#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "test_paths.hpp"

namespace tweezers::model {
namespace {

class Kinematics : public ::testing::Test {
 protected:
  RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  KinematicsWorkspace ws{robot};
  std::mt19937 rng{12345};

  Eigen::VectorXd random_q() {
    Eigen::VectorXd q(robot.num_actuated());
    for (int i = 0; i < q.size(); ++i) {
      const auto& l = robot.joint_limits()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    return q;
  }
  PassiveState random_passive() {
    PassiveState p;
    p.grip_angle = std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
    p.jaw_opening = std::uniform_real_distribution<double>(0.0, 0.015)(rng);
    return p;
  }
};

// Central differences have O(h^2) truncation and O(eps/h) rounding: h = 1e-6 m or rad keeps
// both near 1e-10 for these ~0.1 m lever arms.
constexpr double kStep = 1e-6;

TEST_F(Kinematics, PositionJacobianMatchesFiniteDifferences) {
  for (const char* name :
       {"tweezers_tip", "tweezers_tip_left", "thumb_right_fingertip", "index_fingertip", "palm"}) {
    const LinkIndex link = robot.link_index(name);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = random_q();
      const PassiveState p = random_passive();
      Eigen::Matrix3Xd j(3, robot.num_actuated());
      ASSERT_TRUE(position_jacobian(robot, ws, q, p, link, j));
      Eigen::Matrix3Xd fd(3, robot.num_actuated());
      for (int c = 0; c < q.size(); ++c) {
        Eigen::VectorXd qp = q, qm = q;
        qp[c] += kStep;
        qm[c] -= kStep;
        fd.col(c) =
            (link_position(robot, ws, qp, p, link) - link_position(robot, ws, qm, p, link)) /
            (2.0 * kStep);
      }
      ASSERT_GT(j.norm(), 0.0);
      EXPECT_LT((j - fd).norm() / j.norm(), 1e-6) << name << " trial " << trial;
    }
  }
}

TEST_F(Kinematics, PassiveJacobianMatchesFiniteDifferences) {
  const LinkIndex link = robot.link_index("tweezers_tip_left");
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_q();
    const PassiveState p = random_passive();
    Eigen::Matrix<double, 3, 2> j;
    ASSERT_TRUE(passive_jacobian(robot, ws, q, p, link, j));
    PassiveState gp = p, gm = p, jp = p, jm = p;
    gp.grip_angle += kStep;
    gm.grip_angle -= kStep;
    jp.jaw_opening += kStep;
    jm.jaw_opening -= kStep;
    Eigen::Matrix<double, 3, 2> fd;
    fd.col(0) = (link_position(robot, ws, q, gp, link) - link_position(robot, ws, q, gm, link)) /
                (2.0 * kStep);
    fd.col(1) = (link_position(robot, ws, q, jp, link) - link_position(robot, ws, q, jm, link)) /
                (2.0 * kStep);
    EXPECT_LT((j - fd).norm() / j.norm(), 1e-6) << "trial " << trial;
    EXPECT_NEAR(j.col(1).norm(), 0.5, 1e-12);  // one arm moves half the gap
  }
}

TEST_F(Kinematics, JacobianReportsThePositionItUsed) {
  const Eigen::VectorXd q = random_q();
  const PassiveState p = random_passive();
  const LinkIndex tip = robot.link_index("tweezers_tip");
  Eigen::Matrix3Xd j(3, robot.num_actuated());
  Eigen::Vector3d position;
  ASSERT_TRUE(position_jacobian(robot, ws, q, p, tip, j, &position));
  EXPECT_EQ(position, link_position(robot, ws, q, p, tip));
}

TEST_F(Kinematics, AllPosesAgreeWithSingleLinkPoses) {
  const Eigen::VectorXd q = random_q();
  const PassiveState p = random_passive();
  ASSERT_TRUE(update_all_poses(robot, ws, q, p));
  std::vector<Eigen::Isometry3d> all;
  for (int i = 0; i < robot.num_links(); ++i) all.push_back(ws.pose(i));
  KinematicsWorkspace other(robot);
  for (int i = 0; i < robot.num_links(); ++i) {
    EXPECT_TRUE(link_pose(robot, other, q, p, i).isApprox(all[static_cast<std::size_t>(i)], 1e-14))
        << robot.link(i).name;
  }
}

TEST_F(Kinematics, SliderMovesEverythingAlongX) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  const LinkIndex tip = robot.link_index("tweezers_tip");
  const Eigen::Vector3d before = link_position(robot, ws, q, {}, tip);
  q[*robot.find_actuated("slider")] = 0.1;
  const Eigen::Vector3d after = link_position(robot, ws, q, {}, tip);
  EXPECT_TRUE((after - before).isApprox(Eigen::Vector3d(0.1, 0.0, 0.0), 1e-12));
}

TEST_F(Kinematics, WrongSizesAreRefusedNotGuessed) {
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(robot.num_actuated() - 1);
  const LinkIndex tip = robot.link_index("tweezers_tip");
  EXPECT_TRUE(link_position(robot, ws, short_q, {}, tip).hasNaN());
  Eigen::Matrix3Xd j(3, robot.num_actuated());
  EXPECT_FALSE(position_jacobian(robot, ws, short_q, {}, tip, j));
  Eigen::Matrix3Xd narrow(3, robot.num_actuated() - 1);
  EXPECT_FALSE(
      position_jacobian(robot, ws, Eigen::VectorXd::Zero(robot.num_actuated()), {}, tip, narrow));
  EXPECT_TRUE(
      link_position(robot, ws, Eigen::VectorXd::Zero(robot.num_actuated()), {}, -1).hasNaN());
  EXPECT_TRUE(
      link_position(robot, ws, Eigen::VectorXd::Zero(robot.num_actuated()), {}, robot.num_links())
          .hasNaN());
  EXPECT_FALSE(robot.within_limits(short_q));
}

TEST_F(Kinematics, WithinLimits) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  EXPECT_TRUE(robot.within_limits(q));
  q[0] = robot.joint_limits()[0].upper + 1e-9;
  EXPECT_FALSE(robot.within_limits(q));
  q[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(robot.within_limits(q));
}

TEST_F(Kinematics, UnknownLinkNameIsAnError) {
  EXPECT_FALSE(robot.find_link("no_such_link").has_value());
  EXPECT_THROW(robot.link_index("no_such_link"), std::runtime_error);
}

}  // namespace
}  // namespace tweezers::model
