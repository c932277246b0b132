#pragma once
// What the servo's controller derives from its model once, at construction: the tool's
// geometry for the grip forces, the image-space free fall of the downward intercept, the
// strategy's air row, and which links one forward-kinematics pass covers.
#include <string>

#include "model/camera.hpp"
#include "model/grip.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "services/servo/config.hpp"
#include "services/servo/grip_forces.hpp"
#include "services/servo/intercept.hpp"
#include "services/servo/strategy.hpp"

namespace tweezers::servo {

// The tool's inertia, pose and grip axis at home with the jaws open.
ToolGeometry tool_geometry(const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                           const std::string& tool_link, model::LinkIndex tip,
                           const model::GripModel& grip);

InterceptParams intercept_params(const ServoConfig& c, const model::Camera& camera,
                                 const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                                 model::LinkIndex tip, const model::GripModel& grip);

StrategyParams strategy_params(const ServoConfig& c, const model::Camera& camera,
                               const model::RobotModel& robot, model::KinematicsWorkspace& ws,
                               model::LinkIndex tip, const model::GripModel& grip);

// Whether link is leaf or one of its ancestors: then leaf's forward kinematics gives
// link's pose too.
bool on_chain(const model::RobotModel& robot, model::LinkIndex link, model::LinkIndex leaf);

}  // namespace tweezers::servo
