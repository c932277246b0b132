// libFuzzer target for the URDF loader (model/urdf_loader.cpp: urdfdom and tinyxml2 parse,
// the project validates): any bytes must be refused with a ModelError or give a model
// whose forward kinematics and Jacobians run without a crash, leak or undefined
// behaviour. The text is loaded twice: with no passive joints (so small documents reach
// the validation of every joint) and with the hand's default passive joints.
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/kinematics.hpp"
#include "model/model_error.hpp"
#include "model/robot_model.hpp"

namespace m = tweezers::model;

static void exercise(const m::RobotModel& model) {
  // Mid-limit configuration: the model promises lower <= upper for every joint.
  Eigen::VectorXd q(model.num_actuated());
  for (int i = 0; i < model.num_actuated(); ++i) {
    const m::JointLimit& l = model.joint_limits()[static_cast<std::size_t>(i)];
    if (!(l.lower <= l.upper)) __builtin_trap();
    q[i] = 0.5 * (l.lower + l.upper);
  }
  if (!model.within_limits(q)) __builtin_trap();
  m::KinematicsWorkspace ws(model);
  const m::PassiveState passive{0.01, 0.002};
  update_all_poses(model, ws, q, passive);
  Eigen::Matrix3Xd jacobian(3, model.num_actuated());
  Eigen::Matrix<double, 3, 2> passive_jacobian;
  for (m::LinkIndex link = 0; link < model.num_links(); ++link) {
    position_jacobian(model, ws, q, passive, link, jacobian);
    m::passive_jacobian(model, ws, q, passive, link, passive_jacobian);
  }
}

static void load(const std::string& xml, const m::ModelOptions& options) {
  try {
    exercise(m::RobotModel::from_urdf_string(xml, "fuzz.urdf", options));
  } catch (const m::ModelError&) {
    // refused, with a message: what a bad file should get
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  load(xml, m::ModelOptions{.passive = {}});
  load(xml, m::ModelOptions{});
  return 0;
}
