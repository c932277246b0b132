// tweezers-model: the robot model from the command line, for people and for scripts
// (--json). joints: the actuated order, limits and model_hash; fk: a link's pose; jacobian:
// its 3xN position Jacobian (and with --camera its pixel and 2xN image Jacobian).
#include <Eigen/Geometry>
#include <cstdio>
#include <exception>
#include <string>

#include "common/cli.hpp"
#include "common/config.hpp"
#include "common/json.hpp"
#include "common/run_main.hpp"
#include "model/camera.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "model/model_error.hpp"
#include "model/robot_model.hpp"

namespace {

using tweezers::common::Cli;
using tweezers::common::JsonWriter;
namespace model = tweezers::model;

const char* type_name(model::JointType t) {
  switch (t) {
    case model::JointType::kRevolute:
      return "revolute";
    case model::JointType::kPrismatic:
      return "prismatic";
    case model::JointType::kFixed:
      return "fixed";
  }
  return "?";
}

Eigen::VectorXd read_q(const Cli& cli, const model::RobotModel& robot) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  if (!cli.has("q")) return q;
  const auto values = cli.get_doubles("q");
  if (static_cast<int>(values.size()) != robot.num_actuated()) {
    throw tweezers::common::CliError(
        "--q has " + std::to_string(values.size()) + " values; the model has " +
        std::to_string(robot.num_actuated()) + " actuated joints (see 'tweezers-model joints')");
  }
  for (int i = 0; i < robot.num_actuated(); ++i) q[i] = values[static_cast<std::size_t>(i)];
  return q;
}

void names(JsonWriter& j, const model::RobotModel& robot) {
  j.key("joints").begin_array();
  for (const auto& n : robot.actuated_joint_names()) j.value(n);
  j.end_array();
}

int joints(const model::RobotModel& robot, bool json) {
  if (json) {
    JsonWriter j;
    j.begin_object().key("robot").value(robot.name());
    j.key("model_hash").value(static_cast<std::uint64_t>(robot.model_hash()));
    j.key("actuated").begin_array();
    for (std::size_t i = 0; i < robot.joint_limits().size(); ++i) {
      const auto& l = robot.joint_limits()[i];
      j.begin_object().key("index").value(static_cast<std::uint64_t>(i)).key("name").value(l.name);
      j.key("type")
          .value(type_name(l.type))
          .key("lower")
          .value(l.lower)
          .key("upper")
          .value(l.upper);
      j.key("velocity").value(l.velocity).key("effort").value(l.effort).end_object();
    }
    j.end_array().key("passive").begin_array();
    for (std::size_t i = 0; i < robot.passive_joints().size(); ++i) {
      const auto& p = robot.passive_joints()[i];
      const auto& l = robot.passive_joint_limits()[i];
      j.begin_object().key("name").value(p.joint);
      j.key("source").value(p.source == model::PassiveSource::kGripAngle ? "grip_angle"
                                                                         : "jaw_opening");
      j.key("scale").value(p.scale).key("lower").value(l.lower).key("upper").value(l.upper);
      j.end_object();
    }
    j.end_array().end_object();
    std::puts(j.str().c_str());
    return 0;
  }
  std::printf("robot %s, %d actuated joints, model_hash 0x%08x\n", robot.name().c_str(),
              robot.num_actuated(), robot.model_hash());
  std::printf("%3s %-20s %-9s %10s %10s %10s %8s\n", "#", "joint", "type", "lower", "upper",
              "velocity", "effort");
  for (std::size_t i = 0; i < robot.joint_limits().size(); ++i) {
    const auto& l = robot.joint_limits()[i];
    std::printf("%3zu %-20s %-9s %10.4f %10.4f %10.4f %8.3f\n", i, l.name.c_str(),
                type_name(l.type), l.lower, l.upper, l.velocity, l.effort);
  }
  for (std::size_t i = 0; i < robot.passive_joints().size(); ++i) {
    const auto& p = robot.passive_joints()[i];
    const auto& l = robot.passive_joint_limits()[i];
    std::printf("passive %-20s = %g * %-11s in [%g, %g]\n", p.joint.c_str(), p.scale,
                p.source == model::PassiveSource::kGripAngle ? "grip_angle" : "jaw_opening",
                l.lower, l.upper);
  }
  return 0;
}

// A matrix as an array of its rows.
template <class Matrix>
void matrix_json(JsonWriter& j, const char* key, const Matrix& m) {
  j.key(key).begin_array();
  for (int r = 0; r < m.rows(); ++r) {
    j.begin_array();
    for (int c = 0; c < m.cols(); ++c) j.value(m(r, c));
    j.end_array();
  }
  j.end_array();
}

int fk_or_jacobian(const Cli& cli, const model::RobotModel& robot, bool jacobian) {
  const Eigen::VectorXd q = read_q(cli, robot);
  model::PassiveState passive;
  passive.grip_angle = cli.get_double("grip-angle");
  passive.jaw_opening = cli.get_double("jaw-opening");
  const model::LinkIndex link = robot.link_index(cli.get("link"));
  model::KinematicsWorkspace ws(robot);
  const Eigen::Isometry3d pose = model::link_pose(robot, ws, q, passive, link);
  Eigen::Matrix3Xd jp(3, robot.num_actuated());
  model::position_jacobian(robot, ws, q, passive, link, jp);

  std::optional<model::Camera> camera;
  if (cli.has("camera")) camera = model::Camera::from_yaml_file(cli.get("camera"));
  Eigen::Vector2d uv(NAN, NAN);
  Eigen::Matrix2Xd ji = Eigen::Matrix2Xd::Constant(2, robot.num_actuated(), NAN);
  bool projected = false;
  if (camera) projected = model::image_jacobian(*camera, robot, ws, q, passive, link, ji, &uv);

  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond rot(pose.linear());
  if (cli.has("json")) {
    JsonWriter j;
    j.begin_object().key("link").value(cli.get("link"));
    names(j, robot);
    j.key("model_hash").value(static_cast<std::uint64_t>(robot.model_hash()));
    j.key("q").begin_array();
    for (int i = 0; i < q.size(); ++i) j.value(q[i]);
    j.end_array();
    j.key("grip_angle").value(passive.grip_angle).key("jaw_opening").value(passive.jaw_opening);
    j.key("within_limits").value(robot.within_limits(q));
    j.key("position").array(std::vector<double>{p.x(), p.y(), p.z()});
    j.key("quaternion_wxyz").array(std::vector<double>{rot.w(), rot.x(), rot.y(), rot.z()});
    if (jacobian) matrix_json(j, "jacobian", jp);
    if (camera) {
      j.key("projected").value(projected);
      j.key("uv").array(std::vector<double>{uv.x(), uv.y()});
      j.key("in_view").value(projected && camera->in_view(uv));
      if (jacobian) matrix_json(j, "image_jacobian", ji);
    }
    j.end_object();
    std::puts(j.str().c_str());
    return 0;
  }
  std::printf(
      "%s at q%s: position [%.6f, %.6f, %.6f] m, quaternion wxyz [%.6f, %.6f, %.6f, %.6f]\n",
      cli.get("link").c_str(), robot.within_limits(q) ? "" : " (OUTSIDE LIMITS)", p.x(), p.y(),
      p.z(), rot.w(), rot.x(), rot.y(), rot.z());
  if (camera) {
    if (projected) {
      std::printf("pixel (u, v) = (%.2f, %.2f)%s\n", uv.x(), uv.y(),
                  camera->in_view(uv) ? "" : " (outside the image)");
    } else {
      std::printf("pixel: not projectable (behind or too near the camera)\n");
    }
  }
  if (jacobian) {
    std::printf("%-20s %12s %12s %12s", "joint", "dx/dq", "dy/dq", "dz/dq");
    if (camera) std::printf(" %12s %12s", "du/dq", "dv/dq");
    std::printf("\n");
    for (int c = 0; c < jp.cols(); ++c) {
      std::printf("%-20s %12.6f %12.6f %12.6f",
                  robot.actuated_joint_names()[static_cast<std::size_t>(c)].c_str(), jp(0, c),
                  jp(1, c), jp(2, c));
      if (camera) std::printf(" %12.3f %12.3f", ji(0, c), ji(1, c));
      std::printf("\n");
    }
  }
  return 0;
}

// The options every command takes, and those of fk and jacobian.
void common_options(Cli& c) {
  c.option("urdf", "FILE", "robot description", "config/robot/hand.urdf")
      .flag("json", "print JSON");
}
void pose_options(Cli& c) {
  common_options(c);
  c.option("link", "NAME", "link whose pose (fk) or Jacobian (jacobian) is wanted", "tweezers_tip")
      .option("q", "Q1,Q2,...", "actuated joint values in 'joints' order (default: all 0, home)")
      .option("grip-angle", "RAD", "passive grip angle", "0")
      .option("jaw-opening", "M", "tweezers tip gap", "0")
      .option("camera", "FILE", "camera YAML: also print the pixel and the image Jacobian");
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("tweezers-model", "Joint table, forward kinematics and Jacobians of the hand's URDF.");
  common_options(cli.command("joints", "the actuated joints in order, their limits, model_hash"));
  pose_options(cli.command("fk", "forward kinematics: a link's pose"));
  pose_options(cli.command("jacobian", "a link's 3xN position Jacobian (--camera: the image one)"));
  cli.epilog(
      "Examples:\n"
      "  tweezers-model joints --json\n"
      "  tweezers-model fk --link tweezers_tip --camera config/camera/camera.yaml\n"
      "  tweezers-model jacobian --q 0,0.1,0,0,0,0,0.2,0,0,0,0 --json\n"
      "Exit status: 0 ok, 1 bad model or input, 2 usage error.\n");
  if (auto code = cli.parse(argc, argv)) return *code;
  return tweezers::common::run_main("tweezers-model", [&]() -> int {
    const std::string command = cli.chosen_command();
    if (command.empty()) {
      throw tweezers::common::CliError("expected a COMMAND: joints, fk or jacobian (see --help)");
    }
    const Cli& sub = cli.subcommand(command);
    const auto robot = model::RobotModel::from_urdf_file(sub.get("urdf"));
    if (command == "joints") return joints(robot, sub.has("json"));
    return fk_or_jacobian(sub, robot, command == "jacobian");
  });
}
