#include "tests/servo/sim_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/config.hpp"
#include "sim/world/rng.hpp"

namespace tweezers::servo::testing {

namespace {
ServoConfig edited(ServoConfig c, void (*edit)(ServoConfig&)) {
  if (edit != nullptr) edit(c);
  return c;
}

// The figures of one frame's truth the trial reports (SimTrial's extremes and the
// moment the grain falls level with the tip).
void observe(const sim::Truth& t, std::uint64_t frame, SimTrial& out) {
  out.max_passive = std::max(out.max_passive, std::abs(t.passive_angle));
  if (std::isnan(out.tip_vz_at_level) && frame > 0 && t.target_vel.z() < 0.0 &&
      t.target_pos.z() <= t.tip_pos.z()) {
    out.tip_vz_at_level = t.tip_vel.z();
    out.grain_vz_at_level = t.target_vel.z();
  }
  if ((t.target_pos - t.tip_pos).norm() < 0.008) {
    const double rel = (t.target_vel - t.tip_vel).norm();
    if (std::isnan(out.closest_rel_speed) || rel < out.closest_rel_speed) {
      out.closest_rel_speed = rel;
    }
  }
}

JointStateIn joint_state(const sim::World& world, std::uint64_t frame, std::uint64_t stamp_ns,
                         int n) {
  JointStateIn js;
  js.seq = frame + 1;
  js.stamp_ns = stamp_ns;
  js.count = n;
  for (int i = 0; i < n; ++i) {
    js.q[static_cast<std::size_t>(i)] = world.q()(i);
    js.qdot[static_cast<std::size_t>(i)] = world.qdot()(i);
  }
  js.grip_opening = world.passive().jaw_opening;
  js.passive_angle = world.passive().grip_angle;
  return js;
}

// One line per frame (LAB_TRACE), with the joints and the command when LAB_Q is set.
void print_trace(std::FILE* trace, const sim::Truth& t, const StatusOut& status,
                 const sim::World& world, const CommandOut& cmd, int n) {
  std::fprintf(trace,
               "%.4f vis %d g_z %.4f g_vz %.3f g_x %.4f tip_z %.4f tip_vz %.3f tip_x %.4f "
               "tgt_v %.1f tip_v %.1f eu %.1f ev %.1f pas %.3f sq %.2f gap %.4f %s %s\n",
               t.t, t.target_visible ? 1 : 0, t.target_pos.z(), t.target_vel.z(), t.target_pos.x(),
               t.tip_pos.z(), t.tip_vel.z(), t.tip_pos.x(), t.target_uv.y(), t.tip_uv.y(),
               status.error_u, status.error_v, t.passive_angle, t.squeeze, t.tip_gap,
               to_string(status.strategy), to_string(status.grasp));
  if (std::getenv("LAB_Q") != nullptr) {
    std::fprintf(trace, "   q");
    for (int i = 0; i < n; ++i) std::fprintf(trace, " %.3f", world.q()(i));
    std::fprintf(trace, "  cmd");
    for (int i = 0; i < n; ++i)
      std::fprintf(trace, " %.2f", cmd.qdot_d[static_cast<std::size_t>(i)]);
    std::fprintf(trace, "\n");
  }
}
}  // namespace

SimLoop::SimLoop(const SimLoopFiles& files, void (*edit)(ServoConfig&))
    : config_(edited(load_servo_config_file(files.servo_yaml), edit)),
      robot_(model::RobotModel::from_urdf_file(config_.urdf_path)),
      camera_(model::Camera::from_yaml_file(config_.camera_path)),
      grip_(model::grip_model_from_yaml_file(config_.tool_path)),
      world_params_(
          sim::load_world_params(common::ConfigMap::load_file(files.sim_yaml).map("world"))),
      scenario_(sim::load_scenario_file(files.scenario_yaml)) {}

SimTrial SimLoop::run(std::uint64_t seed, double noise_px) {
  sim::World world(robot_, camera_, grip_, world_params_);
  Controller ctl(config_, robot_, camera_, grip_);
  world.reset(scenario_, seed);
  ctl.reset(seed);
  sim::SimRng rng(seed ^ 0x9e3779b97f4a7c15ULL);

  const double period = 1.0 / scenario_.fps;
  const auto period_ns = static_cast<std::uint64_t>(period * 1e9 + 0.5);
  const int n = robot_.num_actuated();
  sim::HandCommand hand;
  hand.qdot_d = Eigen::VectorXd::Zero(n);
  hand.q_d = Eigen::VectorXd::Zero(n);
  CommandOut cmd;
  StatusOut status;
  SimTrial out;
  bool have_last = false;
  bool last_target_valid = false;
  Eigen::Vector2d last_target = Eigen::Vector2d::Zero(), last_tip = Eigen::Vector2d::Zero();

  for (std::uint64_t frame = 0;; ++frame) {
    const sim::Truth& t = world.truth();
    observe(t, frame, out);
    if (t.outcome != sim::Outcome::kRunning || t.t > scenario_.duration_s) break;

    FeaturesIn f;
    f.frame_seq = frame + 1;
    f.exposure_ns = (frame + 1) * period_ns;
    const Eigen::Vector2d target =
        t.target_uv + noise_px * Eigen::Vector2d(rng.normal(), rng.normal());
    const Eigen::Vector2d tip = t.tip_uv + noise_px * Eigen::Vector2d(rng.normal(), rng.normal());
    f.target.valid = t.target_visible;
    if (f.target.valid) {
      f.target.u = target.x();
      f.target.v = target.y();
      if (last_target_valid) {
        f.target.du = (target.x() - last_target.x()) / period;
        f.target.dv = (target.y() - last_target.y()) / period;
      }
    }
    f.tip = {true, tip.x(), tip.y(), have_last ? (tip.x() - last_tip.x()) / period : 0.0,
             have_last ? (tip.y() - last_tip.y()) / period : 0.0};
    last_target_valid = f.target.valid;
    last_target = target;
    last_tip = tip;
    have_last = true;

    const JointStateIn js = joint_state(world, frame, f.exposure_ns, n);

    const bool was_closing = cmd.close;
    ctl.step(f, js, f.exposure_ns, cmd, status);
    if (cmd.close && !was_closing && out.closed_at_s < 0.0) {
      out.closed_at_s = t.t;
      out.rel_speed = (t.target_vel - t.tip_vel).norm();
    }
    if (status.grasp == GraspState::kFailed) world.servo_gave_up();
    if (trace != nullptr) print_trace(trace, t, status, world, cmd, n);
    hand.mode =
        cmd.mode == CommandMode::kVelocity ? sim::CommandMode::kVelocity : sim::CommandMode::kHold;
    for (int i = 0; i < n; ++i) hand.qdot_d(i) = cmd.qdot_d[static_cast<std::size_t>(i)];
    hand.grip_force = cmd.grip_force;
    hand.close = cmd.close;
    world.set_command(hand);
    world.run_until(static_cast<double>(frame + 1) * period);
  }
  out.outcome = world.truth().outcome;
  out.strategy = status.strategy;
  out.grasp = status.grasp;
  out.reason = status.reason;
  return out;
}

}  // namespace tweezers::servo::testing
