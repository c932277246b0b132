#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/world/actuator.hpp"

namespace tweezers::sim {
namespace {

TEST(Actuator, FirstOrderResponseReachesTheCommandWithItsTimeConstant) {
  const std::vector<ActuatorLimit> lim{{-10.0, 10.0, 30.0, 1e9}};
  std::vector<double> q{0.0}, qd{0.0};
  const std::vector<double> cmd{2.0};
  const double tau = 0.005, dt = 1e-4;
  for (int i = 0; i < 50; ++i) step_actuators(lim, tau, cmd, q, qd, dt);
  // After one time constant: 1 - 1/e of the step.
  EXPECT_NEAR(qd[0], 2.0 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(Actuator, VelocityAndAccelerationLimitsClip) {
  const std::vector<ActuatorLimit> lim{{-10.0, 10.0, 1.0, 100.0}};
  std::vector<double> q{0.0}, qd{0.0};
  const std::vector<double> cmd{5.0};
  EXPECT_EQ(step_actuators(lim, 0.0, cmd, q, qd, 1e-3), 1);
  EXPECT_NEAR(qd[0], 0.1, 1e-12);  // 100 rad/s^2 for 1 ms
  for (int i = 0; i < 100; ++i) step_actuators(lim, 0.0, cmd, q, qd, 1e-3);
  EXPECT_DOUBLE_EQ(qd[0], 1.0);
}

TEST(Actuator, StopsAtThePositionLimit) {
  const std::vector<ActuatorLimit> lim{{-0.1, 0.1, 5.0, 1e6}};
  std::vector<double> q{0.0}, qd{0.0};
  const std::vector<double> cmd{5.0};
  for (int i = 0; i < 1000; ++i) step_actuators(lim, 0.0, cmd, q, qd, 1e-4);
  EXPECT_DOUBLE_EQ(q[0], 0.1);
  EXPECT_EQ(qd[0], 0.0);
  const std::vector<double> back{-1.0};
  step_actuators(lim, 0.0, back, q, qd, 1e-4);
  EXPECT_LT(q[0], 0.1);
}

}  // namespace
}  // namespace tweezers::sim
