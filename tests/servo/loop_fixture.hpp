#pragma once
// A small kinematic closed loop for the servo tests, on model/ and no DDS: the joints
// follow the commanded velocity exactly (q += qdot_d dt), the tip is seen where model/'s
// camera projects it, and the grain is an image point moving at a set velocity.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "model/camera.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "services/servo/config.hpp"
#include "services/servo/controller.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::servo::testing {

using tweezers::test::source_dir;

struct World {
  ServoConfig config;
  model::RobotModel robot;
  model::Camera camera;
  model::GripModel grip;

  static World load(void (*edit)(ServoConfig&) = nullptr) {
    ServoConfig c = load_servo_config_file(source_dir() + "/config/services/servo.yaml");
    if (edit != nullptr) edit(c);
    return World{c, model::RobotModel::from_urdf_file(c.urdf_path),
                 model::Camera::from_yaml_file(c.camera_path),
                 model::grip_model_from_yaml_file(c.tool_path)};
  }
};

class Loop {
 public:
  explicit Loop(const World& w)
      : w_(w),
        ctl_(w.config, w.robot, w.camera, w.grip),
        ws_(w.robot),
        tip_(w.robot.link_index(w.config.tip_link)),
        q_(Eigen::VectorXd::Zero(w.robot.num_actuated())) {
    gap_ = w.grip.spring.max_opening();
  }

  Controller& controller() { return ctl_; }
  Eigen::VectorXd& q() { return q_; }
  double dt() const { return w_.config.frame_period_s; }
  std::uint64_t now() const { return now_; }

  Eigen::Vector2d tip_uv() {
    const Eigen::Vector3d x = model::link_position(w_.robot, ws_, q_, {passive_, gap_}, tip_);
    return w_.camera.project(x);
  }
  Eigen::Vector3d tip_xyz() {
    return model::link_position(w_.robot, ws_, q_, {passive_, gap_}, tip_);
  }

  // Image-motion scale of the tip after a simulated touchdown (1 = rigid grip).
  void set_image_scale(double s) {
    scale_anchor_ = tip_uv();
    scale_anchor_measured_ = measured_tip();
    image_scale_ = s;
  }
  Eigen::Vector2d measured_tip() {
    if (image_scale_ == 1.0) return tip_uv();
    return scale_anchor_measured_ + image_scale_ * (tip_uv() - scale_anchor_);
  }

  void set_passive(double a) { passive_ = a; }
  // Tips close toward this gap when the command says close (the grain's size).
  void set_grain_gap(double g) { grain_gap_ = g; }

  // One frame: the target at (u, v) moving at (du, dv); returns the step's result.
  StepResult step(bool target_valid, double u, double v, double du, double dv) {
    now_ += static_cast<std::uint64_t>(dt() * 1e9);
    FeaturesIn f;
    f.frame_seq = ++seq_;
    f.exposure_ns = now_ - 1'000'000;
    f.target = {target_valid, u, v, du, dv};
    const Eigen::Vector2d m = measured_tip();
    f.tip = {true, m.x(), m.y(), (m.x() - last_tip_.x()) / dt(), (m.y() - last_tip_.y()) / dt()};
    if (seq_ == 1) f.tip.du = f.tip.dv = 0.0;
    last_tip_ = m;
    JointStateIn js;
    js.seq = seq_;
    js.stamp_ns = now_;
    js.count = static_cast<int>(q_.size());
    for (int i = 0; i < js.count; ++i) {
      js.q[static_cast<std::size_t>(i)] = q_(i);
      js.qdot[static_cast<std::size_t>(i)] = last_qdot_[static_cast<std::size_t>(i)];
    }
    js.grip_opening = gap_;
    js.passive_angle = passive_;
    const StepResult r = ctl_.step(f, js, now_, command, status);
    for (int i = 0; i < js.count; ++i) {
      const double qd = command.qdot_d[static_cast<std::size_t>(i)];
      q_(i) += qd * dt();
      last_qdot_[static_cast<std::size_t>(i)] = qd;
    }
    // The tips close at 0.5 m/s while squeezed past the preload, stopping on the grain.
    if (command.close) gap_ = std::max(grain_gap_, gap_ - 0.5 * dt());
    return r;
  }

  CommandOut command;
  StatusOut status;

 private:
  const World& w_;
  Controller ctl_;
  model::KinematicsWorkspace ws_;
  model::LinkIndex tip_;
  Eigen::VectorXd q_;
  std::array<double, kMaxJoints> last_qdot_{};
  Eigen::Vector2d last_tip_ = Eigen::Vector2d::Zero();
  std::uint64_t now_ = 1'000'000'000;
  std::uint64_t seq_ = 0;
  double passive_ = 0.0;
  double gap_ = 0.0;
  double grain_gap_ = 0.0;
  double image_scale_ = 1.0;
  Eigen::Vector2d scale_anchor_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d scale_anchor_measured_ = Eigen::Vector2d::Zero();
};

}  // namespace tweezers::servo::testing
