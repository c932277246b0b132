#include "model/tool_params.hpp"

#include <optional>

#include "common/config.hpp"
#include "model/model_error.hpp"

namespace tweezers::model {

namespace {
const common::Bounds kPositive{.min = 0.0, .min_exclusive = true};

FingerSkin read_skin(const common::ConfigMap& skin) {
  const bool has_shore = skin.has("shore_a");
  const bool has_e = skin.has("youngs_modulus");
  if (has_shore == has_e) skin.fail("", "give exactly one of shore_a and youngs_modulus");
  double e = 0.0;
  if (has_shore) {
    const double shore = skin.number("shore_a");
    try {
      e = youngs_modulus_from_shore_a(shore);
    } catch (const ModelError& err) {
      skin.fail("shore_a", err.what());
    }
  } else {
    e = skin.number("youngs_modulus", kPositive);
  }
  const double a = skin.number("radius", kPositive);
  const double b = skin.number("thickness", kPositive);
  try {
    return FingerSkin(e, a, b);
  } catch (const ModelError& err) {
    skin.fail("", err.what());
  }
}

TweezersSpring read_spring(const common::ConfigMap& spring) {
  const double k = spring.number("stiffness", kPositive);
  const double preload = spring.number("preload", {.min = 0.0});
  const double max_opening = spring.number("max_opening", kPositive);
  return TweezersSpring(k, preload, max_opening);
}
}  // namespace

GripModel grip_model_from_yaml_file(const std::string& path) {
  return grip_model_from_config(common::ConfigMap::load_file(path));
}

GripModel grip_model_from_config(const common::ConfigMap& map) {
  FingerSkin skin = read_skin(map.map("skin"));
  const auto friction_map = map.map("friction");
  TranslationalFriction friction;
  friction.mu_ts = friction_map.number("mu_ts", kPositive);
  friction.mu_td = friction_map.number("mu_td", kPositive);
  if (friction.mu_td > friction.mu_ts) {
    friction_map.fail("mu_td", "dynamic friction must not exceed static friction mu_ts");
  }
  TweezersSpring spring = read_spring(map.map("spring"));
  map.finish();
  return GripModel{skin, friction, spring};
}

ToolInertia tool_inertia(const RobotModel& model, const std::string& tool_link) {
  const auto index = model.find_link(tool_link);
  if (!index) throw ModelError(model.name() + ": no tool link named '" + tool_link + "'");
  const Link& link = model.link(*index);
  if (!(link.inertial.mass > 0.0)) {
    throw ModelError(model.name() + ": tool link '" + tool_link + "' has no mass in the URDF");
  }
  if (link.joint_type != JointType::kRevolute) {
    throw ModelError(model.name() + ": tool link '" + tool_link +
                     "' does not follow a revolute (passive grip) joint");
  }
  ToolInertia tool;
  tool.mass = link.inertial.mass;
  tool.com = link.inertial.com;
  const Eigen::Vector3d n = link.axis;
  const Eigen::Vector3d off_axis = tool.com - tool.com.dot(n) * n;
  tool.inertia_about_axis =
      n.dot(link.inertial.inertia * n) + tool.mass * off_axis.squaredNorm();  // parallel axis
  return tool;
}

}  // namespace tweezers::model
