#include "services/servo/controller_setup.hpp"

#include <algorithm>

#include "model/tool_params.hpp"

namespace tweezers::servo {

ToolGeometry tool_geometry(const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                           const std::string& tool_link, model::LinkIndex tip,
                           const model::GripModel& grip) {
  ToolGeometry t;
  t.inertia = model::tool_inertia(robot, tool_link);
  const model::LinkIndex tool = robot.link_index(tool_link);
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(robot.num_actuated());
  const model::PassiveState open{0.0, grip.spring.max_opening()};
  t.world_from_tool = model::link_pose(robot, ws, home, open, tool);
  t.grip_axis = (t.world_from_tool.linear() * robot.link(tool).axis).normalized();
  t.tip_point = model::link_position(robot, ws, home, open, tip);
  return t;
}

// Free fall in the image: pixels per second squared at the tip's home, by projecting it
// and a point 1 cm below it (v grows downward in the image).
InterceptParams intercept_params(const ServoConfig& c, const model::Camera& camera,
                                 const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                                 model::LinkIndex tip, const model::GripModel& grip) {
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(robot.num_actuated());
  const Eigen::Vector3d x =
      model::link_position(robot, ws, home, {0.0, grip.spring.max_opening()}, tip);
  const Eigen::Vector2d a = camera.project(x);
  const Eigen::Vector2d b = camera.project(Eigen::Vector3d(x - Eigen::Vector3d(0.0, 0.0, 0.01)));
  InterceptParams p;
  p.gravity_px_s2 = 9.81 * (b.y() - a.y()) / 0.01;
  p.meet_v_px = camera.intrinsics().height - c.downward_meet_margin_px;
  p.accel_px_s2 = p.gravity_px_s2 * c.downward_tip_accel / 9.81;
  p.speed_px_s = p.gravity_px_s2 * c.downward_tip_speed / 9.81;
  p.min_samples = std::max(c.strategy.detect_frames, 2);
  return p;
}

// The strategy's air row: a grain resting on the table (centre at z = radius) plus the
// clearance, projected at the tip's home (the grains start near the tweezers' plane).
StrategyParams strategy_params(const ServoConfig& c, const model::Camera& camera,
                               const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                               model::LinkIndex tip, const model::GripModel& grip) {
  StrategyParams p = c.strategy;
  if (c.strategy_table_clearance_m > 0.0) {
    const Eigen::VectorXd home = Eigen::VectorXd::Zero(robot.num_actuated());
    Eigen::Vector3d x =
        model::link_position(robot, ws, home, {0.0, grip.spring.max_opening()}, tip);
    x.z() = 0.5 * c.downward_grain_diameter + c.strategy_table_clearance_m;
    p.air_row_px = camera.project(x).y();
  }
  return p;
}

bool on_chain(const model::RobotModel& robot, model::LinkIndex link, model::LinkIndex leaf) {
  for (model::LinkIndex i = leaf; i >= 0; i = robot.links()[static_cast<std::size_t>(i)].parent) {
    if (i == link) return true;
  }
  return false;
}

}  // namespace tweezers::servo
