#include "services/servo/controller.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/config.hpp"
#include "model/tool_params.hpp"
#include "services/servo/controller_setup.hpp"
#include "services/servo/jaw_aim.hpp"
#include "services/servo/joint_tables.hpp"
#include "services/servo/saturation.hpp"

namespace tweezers::servo {

namespace {

bool finite_state(const JointStateIn& s, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(s.q[static_cast<std::size_t>(i)]) ||
        !std::isfinite(s.qdot[static_cast<std::size_t>(i)])) {
      return false;
    }
  }
  return std::isfinite(s.grip_opening) && std::isfinite(s.passive_angle);
}

bool finite_point(const ImagePoint& p) noexcept {
  return std::isfinite(p.u) && std::isfinite(p.v) && std::isfinite(p.du) && std::isfinite(p.dv) &&
         std::isfinite(p.sd_px) && p.sd_px >= 0.0;
}

}  // namespace

Controller::Controller(const ServoConfig& config, const model::RobotModel& robot,
                       const model::Camera& camera, const model::GripModel& grip)
    : cfg_(config),
      robot_(robot),
      camera_(camera),
      ws_(robot),
      tip_(robot.link_index(config.tip_link)),
      tool_(robot.link_index(config.tool_link)),
      n_(robot.num_actuated()),
      forces_(servo::grip_forces(grip, tool_geometry(robot, ws_, config.tool_link, tip_, grip),
                                 config.grip)),
      limiter_(robot, robot.link_index(config.tool_link),
               model::tool_inertia(robot, config.tool_link), grip, config.grip_moment_fraction),
      dt_(config.frame_period_s),
      strategy_(strategy_params(config, camera, robot, ws_, tip_, grip)),
      grasp_(config.grasp),
      freshness_(config.freshness),
      rate_(config.rate),
      intercept_(intercept_params(config, camera, robot, ws_, tip_, grip)),
      data_(n_),
      tool_on_tip_chain_(on_chain(robot, tool_, tip_)) {
  if (n_ > kMaxJoints) {
    throw common::ConfigError(cfg_.source + ": the robot has " + std::to_string(n_) +
                              " actuated joints, more than the messages carry (16)");
  }
  JointTables t = joint_tables(cfg_, robot);
  weights_ = std::move(t.weights);
  speed_ = std::move(t.speed);
  accel_ = std::move(t.accel);
  rest_ = std::move(t.rest);
  limits_ = std::move(t.limits);
  // The command applies from the next frame; then the squeeze climbs from the air grip
  // at the thumbs' rate until the tip gap is the grain's diameter and an arm touches it.
  close_lead_s_ =
      dt_ +
      std::max(0.0, grip.spring.squeeze_for_opening(cfg_.downward_grain_diameter) - forces_.air) /
          cfg_.downward_squeeze_rate;
  j_ = TaskMat::Zero(2, n_);
  null_ = JointVec::Zero(n_);
  qdot_ = JointVec::Zero(n_);
  prev_ = JointVec::Zero(n_);
  pinv_ws_.a = TaskMat::Zero(2, n_);
  pinv_ws_.a_pinv = JointTaskMat::Zero(n_, 2);
  reset(0);
}

void Controller::reset(std::uint64_t trial_id) noexcept {
  trial_id_ = trial_id;
  strategy_.reset();
  grasp_.reset();
  freshness_.reset();
  rate_.reset();
  have_ref_passive_ = false;
  have_v_lock_ = false;
  have_down_gain_ = false;
  intercept_.reset();
  have_first_ = false;
  first_ns_ = 0;
  tip_v0_ = 0.0;
  near_table_ = false;
  prev_.setZero();
  contact_ = Contact::kSoftFinger;
  error_u_ = error_v_ = 0.0;
  gain_ = cfg_.gain;
  pinv_report_ = {};
}

double Controller::phase_grip_force() const noexcept {
  if (grasp_.closing()) return forces_.close;
  // Plane: soft-finger in the air like the other cases; point contact only once the
  // tip is about to touch, so the approach's acceleration does not swing the tool.
  if (strategy_.strategy() == Strategy::kPlane && near_table_) return forces_.plane;
  return forces_.air;
}

void Controller::fill_status(StatusOut& s) const noexcept {
  s.strategy = strategy_.strategy();
  s.phase = strategy_.phase();
  s.contact = contact_;
  s.grasp = grasp_.state();
  s.error_u = error_u_;
  s.error_v = error_v_;
  s.gain = gain_;
  s.damping = pinv_report_.damping;
  s.min_singular_value = pinv_report_.min_singular_value;
  s.grip_force = phase_grip_force();
  s.stale_features = stale_;
  s.saturated = saturated_;
  s.reason = grasp_.reason();
}

void Controller::hold(CommandOut& c, StatusOut& s) noexcept {
  c.mode = CommandMode::kHold;
  c.count = n_;
  c.qdot_d.fill(0.0);
  c.grip_force = phase_grip_force();
  c.close = grasp_.closing();
  prev_.setZero();
  fill_status(s);
}

void Controller::missed_deadline(CommandOut& command, StatusOut& status) noexcept {
  ++stale_;
  hold(command, status);
}

StepResult Controller::step(const FeaturesIn& f, const JointStateIn& js, std::uint64_t now_ns,
                            CommandOut& cmd, StatusOut& status) noexcept {
  if (js.count != n_ || !finite_state(js, n_) || !finite_point(f.target) || !finite_point(f.tip)) {
    hold(cmd, status);
    return StepResult::kBadInput;
  }
  const StepResult fresh = freshness_.check(f, js, now_ns);
  if (fresh != StepResult::kOk) {
    ++stale_;
    hold(cmd, status);
    return fresh;
  }
  if (!measure(f, js)) {
    hold(cmd, status);
    return StepResult::kBadInput;
  }

  strategy_.update(f.target, image_time_ns(f));
  if (f.target.valid) {
    if (!have_first_) {
      have_first_ = true;
      first_ns_ = image_time_ns(f);
      tip_v0_ = data_.xi_v;
    }
    intercept_.add(f.target.u, f.target.v, plan_time(f));
  }
  const Strategy strategy = strategy_.strategy();
  Reference ref = tracking_reference(f);
  error_u_ = f.target.u - data_.xi_u;
  error_v_ = f.target.v - data_.xi_v;
  aim_offset(strategy, ref);
  // The downward exponential law and its closing judge the tip point itself; the plane's
  // closing judges the aim point (the tip point itself unless touchdown is on).
  const double err =
      strategy == Strategy::kPlane ? std::hypot(ref.e_u, ref.e_v) : std::hypot(error_u_, error_v_);
  const CloseCheck close = close_check(f, strategy, err);
  // The grasp's clock is the camera's frame count: the 200 ms count from when the vision
  // sensor saw the grain (Sec. IV-C), and a simulation that runs slower or faster than
  // the wall clock (whose stamps must then be moved up now and then to stay fresh) keeps
  // the same timing. Dropped frames are gaps in the count, so they still take time.
  const std::uint64_t image_ns = image_time_ns(f);
  const GraspState g = grasp_.update({.now_ns = image_ns,
                                      .target_valid = f.target.valid,
                                      .error_px = close.error_px,
                                      .on_target_px = close.within_px,
                                      .relative_speed = close.relative_speed,
                                      .may_close = strategy_.may_close(),
                                      .grip_opening = js.grip_opening});
  if (!f.target.valid || strategy == Strategy::kNone || g == GraspState::kWait ||
      g == GraspState::kDone || g == GraspState::kFailed) {
    hold(cmd, status);
    return StepResult::kNoTarget;
  }

  double k = cfg_.gain;
  if (strategy == Strategy::kPlane) {
    k = plane_gain(js);
  } else if (strategy == Strategy::kDownward && cfg_.downward_meet_margin_px > 0.0) {
    intercept_reference(f, ref);
  } else if (strategy == Strategy::kDownward) {
    k = downward_gain(err, image_ns);
  }
  gain_ = k;
  act(k, ref, cmd, status);
  return StepResult::kOk;
}

bool Controller::measure(const FeaturesIn& f, const JointStateIn& js) noexcept {
  CycleData& d = data_;
  for (int i = 0; i < n_; ++i) d.q(i) = js.q[static_cast<std::size_t>(i)];
  if (!have_ref_passive_) {
    have_ref_passive_ = true;
    ref_passive_ = js.passive_angle;
  }
  // The passive joint turning away from where the grip held it means the tweezers
  // pivot at the fingers: point contact (Table I). Sliding is not told apart here.
  contact_ = std::abs(js.passive_angle - ref_passive_) > cfg_.contact_angle_tol
                 ? Contact::kPoint
                 : Contact::kSoftFinger;

  // The cycle's one forward-kinematics pass: the image Jacobian walks the tip's chain,
  // which leaves the world pose of every link on it in ws_, the tool's among them.
  d.passive = {js.passive_angle, js.grip_opening};
  if (!model::image_jacobian(camera_, robot_, ws_, d.q, d.passive, tip_, d.image_j,
                             &d.tip_uv_model)) {
    return false;
  }
  d.tip_world = ws_.pose(tip_).translation();
  d.tool_world =
      tool_on_tip_chain_ ? ws_.pose(tool_) : model::link_pose(robot_, ws_, d.q, d.passive, tool_);
  d.xi_u = f.tip.valid ? f.tip.u : d.tip_uv_model.x();
  d.xi_v = f.tip.valid ? f.tip.v : d.tip_uv_model.y();
  // Tip image velocity: the tracker's, else predicted from the measured joint speeds.
  d.joint_du = d.joint_dv = 0.0;
  for (int i = 0; i < n_; ++i) {
    d.joint_du += d.image_j(0, i) * js.qdot[static_cast<std::size_t>(i)];
    d.joint_dv += d.image_j(1, i) * js.qdot[static_cast<std::size_t>(i)];
  }
  d.tip_du = f.tip.valid ? f.tip.du : d.joint_du;
  d.tip_dv = f.tip.valid ? f.tip.dv : d.joint_dv;
  return true;
}

Reference Controller::tracking_reference(const FeaturesIn& f) noexcept {
  Reference r;
  r.e_u = f.target.u - data_.xi_u;
  r.e_v = f.target.v - data_.xi_v;
  r.ff_u = cfg_.feedforward ? f.target.du : 0.0;
  r.ff_v = cfg_.feedforward ? f.target.dv : 0.0;
  // Upward phase I servoes u only: v's desired value is where the tip already is, held
  // (the paper's "substituting only the u component"), so the tip moves in u alone.
  if (!strategy_.servo_v()) {
    if (!have_v_lock_) {
      have_v_lock_ = true;
      v_lock_ = data_.xi_v;
    }
    r.e_v = v_lock_ - data_.xi_v;
    r.ff_v = 0.0;
  }
  return r;
}

void Controller::aim_offset(Strategy strategy, Reference& ref) noexcept {
  // The grain is aimed at a point behind the tip point along the jaws, not at the tip
  // point. Downward: jaw_point_m back, so a grain still overtaking the tips a little when
  // the arms touch is between them (the capture zone runs from the tip point back).
  // Plane with touchdown: where the jaw line is at the grain's centre with the tip point
  // on the table, so the tips touch down and slide on it as they close (jaw_aim.hpp).
  CycleData& d = data_;
  d.jaw_u = d.jaw_v = 0.0;
  const Eigen::Vector3d axis = d.tool_world.linear().col(0);
  ImageOffset o;
  if (strategy == Strategy::kDownward) {
    o = jaw_offset(camera_, d.tip_world, axis, cfg_.downward_jaw_point_m);
  } else if (strategy == Strategy::kPlane && cfg_.plane_touchdown) {
    const TouchdownAim aim{.grain_radius_m = 0.5 * cfg_.downward_grain_diameter,
                           .touch_depth_m = cfg_.plane_touch_depth_m,
                           .below_centre_m = cfg_.plane_below_centre_m,
                           .max_m = cfg_.plane_jaw_reach_m};
    o = touchdown_offset(camera_, d.tip_world, axis, touchdown_jaw_point(axis, aim),
                         aim.below_centre_m);
    ref.e_u += o.du;
    ref.e_v += o.dv;
  }
  d.jaw_u = o.du;
  d.jaw_v = o.dv;
}

CloseCheck Controller::close_check(const FeaturesIn& f, Strategy strategy,
                                   double err) const noexcept {
  const CycleData& d = data_;
  CloseCheck c{.error_px = err,
               .within_px = 0.0,
               .relative_speed = std::hypot(f.target.du - d.tip_du, f.target.dv - d.tip_dv)};
  // Only while approaching: once closing, the held grain no longer falls as fitted.
  if (strategy != Strategy::kDownward || !(cfg_.downward_meet_margin_px > 0.0) || !f.target.valid ||
      grasp_.state() != GraspState::kApproach) {
    return c;
  }
  // Close ahead: what counts is where the tip and the grain are when the arms touch,
  // close_lead_s_ from now. The grain by its fitted fall; the tip by the plan's motion
  // over that time, from where it is. Measured now, a falling grain that the tip is
  // catching up with is only "on the tip" once it is already passing it.
  const double t = plan_time(f), t1 = t + close_lead_s_;
  const double v0 = tip_v0_ - cfg_.downward_rise_px;
  const InterceptRef r0 = intercept_.reference(t, v0);
  const InterceptRef r1 = intercept_.reference(t1, v0);
  double gu = 0.0, gv = 0.0, gdu = 0.0, gdv = 0.0;
  if (r0.valid && r1.valid && intercept_.predict(t1, gu, gv, gdu, gdv)) {
    c.within_px = cfg_.downward_close_within_px;
    c.error_px =
        std::hypot(gu + d.jaw_u - (d.xi_u + r1.u - r0.u), gv + d.jaw_v - (d.xi_v + r1.v - r0.v));
    // The tip's velocity from the measured joint speeds: the tracker's lags while the
    // tip accelerates down (its filter), which read as a grain still passing.
    c.relative_speed =
        std::hypot(gdu - (d.joint_du + r1.du - r0.du), gdv - (d.joint_dv + r1.dv - r0.dv));
  }
  return c;
}

double Controller::plane_gain(const JointStateIn& js) noexcept {
  // The table is z = 0 (docs/frames.md); hysteresis keeps a bounce from toggling it.
  const double tip_z = data_.tip_world.z();
  if (tip_z < cfg_.touch_height_m) {
    near_table_ = true;
  } else if (tip_z > 2.0 * cfg_.touch_height_m) {
    near_table_ = false;
  }
  // Eq. 10 with |dxi/dx| against the rigid-grip kinematics (passive angle frozen where
  // the grip held it): after touchdown the tip moves less in the image than the hand's
  // motion says, and the gain rises. Not the measured configuration: its own pass.
  const Eigen::Vector3d x = model::link_position(
      robot_, ws_, data_.q, model::PassiveState{ref_passive_, js.grip_opening}, tip_);
  const double rate = rate_.update(data_.xi_u, data_.xi_v, x.x(), x.y(), x.z());
  return eq10_gain(cfg_.gain, rate_.has_rate() ? rate : cfg_.plane.b, cfg_.plane);
}

void Controller::intercept_reference(const FeaturesIn& f, Reference& r) const noexcept {
  const InterceptRef ref = intercept_.reference(plan_time(f), tip_v0_ - cfg_.downward_rise_px);
  if (ref.valid) {
    r.e_u = ref.u + data_.jaw_u - data_.xi_u;
    r.e_v = ref.v + data_.jaw_v - data_.xi_v;
    r.ff_u = ref.du;
    r.ff_v = ref.dv;
  }
}

double Controller::downward_gain(double err, std::uint64_t image_ns) noexcept {
  if (!have_down_gain_) {
    have_down_gain_ = true;
    const double left =
        std::max(cfg_.grasp.timeout_s - grasp_.since_seen(image_ns) - cfg_.downward_closing_s,
                 cfg_.frame_period_s);
    down_gain_ = servo::downward_gain(err, {.tolerance = cfg_.grasp.on_target_px,
                                            .time_left = left,
                                            .k_min = cfg_.downward_k_min,
                                            .k_max = cfg_.downward_k_max});
  }
  return down_gain_;
}

void Controller::act(double k, const Reference& r, CommandOut& cmd, StatusOut& status) noexcept {
  j_ = data_.image_j;
  TaskVec xidot(2);
  xidot << k * r.e_u + r.ff_u, k * r.e_v + r.ff_v;
  pinv_report_ = weighted_damped_pinv(j_, weights_, cfg_.pinv, pinv_ws_);
  null_space_motion(data_.q, rest_, limits_, weights_, cfg_.null_space, null_);
  resolve(pinv_ws_, weights_, xidot, null_, qdot_);
  const SaturationReport sat = saturate(qdot_, prev_, speed_, accel_, dt_);
  const double beta =
      limiter_.scale(ws_, data_.q, data_.passive, prev_, qdot_, dt_, phase_grip_force());
  if (beta < 1.0) qdot_ = prev_ + beta * (qdot_ - prev_);
  if (sat.saturated() || beta < 1.0) ++saturated_;
  prev_ = qdot_;

  cmd.mode = CommandMode::kVelocity;
  cmd.count = n_;
  cmd.qdot_d.fill(0.0);
  for (int i = 0; i < n_; ++i) cmd.qdot_d[static_cast<std::size_t>(i)] = qdot_(i);
  cmd.grip_force = phase_grip_force();
  cmd.close = grasp_.closing();
  fill_status(status);
}

}  // namespace tweezers::servo
