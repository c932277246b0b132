#include <gtest/gtest.h>

#include "services/servo/null_space.hpp"
#include "services/servo/pseudo_inverse.hpp"

namespace tweezers::servo {
namespace {

TaskMat jacobian_2x4() {
  TaskMat j(2, 4);
  j << 1000.0, 200.0, -50.0, 0.0,  //
      0.0, 300.0, 400.0, 0.0;
  return j;
}

TEST(PseudoInverse, ReproducesTheTaskVelocityWhenWellConditioned) {
  const TaskMat j = jacobian_2x4();
  JointVec w(4);
  w << 2.0, 30.0, 30.0, 0.0;
  PinvWorkspace ws;
  const PinvReport r = weighted_damped_pinv(j, w, {.epsilon = 1.0, .lambda_max = 10.0}, ws);
  EXPECT_FALSE(r.singular);
  EXPECT_EQ(r.damping, 0.0);
  TaskVec xidot(2);
  xidot << 120.0, -80.0;
  JointVec zero = JointVec::Zero(4), qdot;
  resolve(ws, w, xidot, zero, qdot);
  const TaskVec achieved = j * qdot;
  EXPECT_NEAR(achieved(0), 120.0, 1e-9);
  EXPECT_NEAR(achieved(1), -80.0, 1e-9);
  EXPECT_EQ(qdot(3), 0.0);  // weight 0: not a task joint
}

TEST(PseudoInverse, SpendsMotionInProportionToSpeedLimits) {
  // Two joints that move the image point equally: the one allowed to go 3x faster
  // takes 3x the motion (weighted least norm), not half and half.
  TaskMat j(1, 2);
  j << 100.0, 100.0;
  JointVec w(2);
  w << 1.0, 3.0;
  PinvWorkspace ws;
  weighted_damped_pinv(j, w, {.epsilon = 1e-6, .lambda_max = 0.0}, ws);
  TaskVec xidot(1);
  xidot << 50.0;
  JointVec qdot;
  resolve(ws, w, xidot, JointVec::Zero(2), qdot);
  EXPECT_NEAR(qdot(1) / qdot(0), 9.0, 1e-9);  // qdot = W^2 J^T (...): w_i^2 ratio
  EXPECT_NEAR((j * qdot)(0), 50.0, 1e-9);
}

TEST(PseudoInverse, DampsAndReportsNearASingularity) {
  TaskMat j(2, 2);
  j << 100.0, 100.0,  //
      100.0, 100.0 + 1e-6;
  JointVec w = JointVec::Ones(2);
  PinvWorkspace ws;
  const PinvReport r = weighted_damped_pinv(j, w, {.epsilon = 5.0, .lambda_max = 2.0}, ws);
  EXPECT_TRUE(r.singular);
  EXPECT_LT(r.min_singular_value, 1e-5);
  EXPECT_NEAR(r.damping, 2.0, 1e-6);
  TaskVec xidot(2);
  xidot << 100.0, -100.0;  // asks for motion the joints cannot make
  JointVec qdot;
  resolve(ws, w, xidot, JointVec::Zero(2), qdot);
  EXPECT_TRUE(qdot.allFinite());
  EXPECT_LT(qdot.norm(), 1.0);  // undamped this would be ~1e8
}

TEST(PseudoInverse, NullSpaceMotionDoesNotMoveTheImagePoint) {
  const TaskMat j = jacobian_2x4();
  JointVec w(4);
  w << 2.0, 30.0, 30.0, 30.0;
  PinvWorkspace ws;
  weighted_damped_pinv(j, w, {.epsilon = 1e-6, .lambda_max = 0.0}, ws);
  JointVec q(4), rest(4);
  q << 0.1, 0.2, -0.3, 0.9;
  rest << 0.0, 0.5, 0.0, 0.0;
  JointLimits lim{JointVec::Constant(4, -1.0), JointVec::Constant(4, 1.0), w};
  JointVec null;
  null_space_motion(q, rest, lim, w, {.posture_gain = 5.0, .limit_gain = 20.0, .limit_margin = 0.1},
                    null);
  EXPECT_NEAR(null(3), 5.0 * -0.9 - 20.0 * (0.2 - 0.1), 1e-12);  // posture + limit push
  JointVec qdot;
  TaskVec xidot = TaskVec::Zero(2);
  resolve(ws, w, xidot, null, qdot);
  EXPECT_GT(qdot.norm(), 0.1);
  EXPECT_NEAR((j * qdot).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace tweezers::servo
