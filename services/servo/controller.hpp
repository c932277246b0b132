#pragma once
// One servo cycle (Sec. III-B): from the newest features and joint state to a joint
// command and a status. Everything is allocated at construction; step() is noexcept and
// allocation-free.
//
//   e        = xi_d - xi            (target minus measured tip, image) [px]
//   J        = df/dx dg/dq          (model/, at the measured q and passive state, Eq. 7)
//   qdot_d   = W (J W)^+ (k e + xidot_d) + null-space posture term    (Eq. 8, sign fixed)
//   then velocity and acceleration saturation that keep direction,
// with k, the image rows and the grip chosen by the strategy and grasp state.
#include <Eigen/Core>
#include <cstdint>

#include "model/camera.hpp"
#include "model/grip.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "services/servo/config.hpp"
#include "services/servo/cycle_data.hpp"
#include "services/servo/grip_accel.hpp"
#include "services/servo/grip_forces.hpp"
#include "services/servo/intercept.hpp"
#include "services/servo/types.hpp"

namespace tweezers::servo {

class Controller {
 public:
  // Throws common::ConfigError (joint names not in the model, posture out of limits),
  // GripError (no grip force for a phase) or model::ModelError (tip link missing).
  Controller(const ServoConfig& config, const model::RobotModel& robot, const model::Camera& camera,
             const model::GripModel& grip);

  // A new trial: forget the strategy, the grasp and the last frame.
  void reset(std::uint64_t trial_id) noexcept;

  // One cycle on a new features message.
  StepResult step(const FeaturesIn& features, const JointStateIn& joints, std::uint64_t now_ns,
                  CommandOut& command, StatusOut& status) noexcept;

  // No features arrived within the deadline: hold and count it.
  void missed_deadline(CommandOut& command, StatusOut& status) noexcept;

  std::uint64_t trial_id() const noexcept { return trial_id_; }
  int num_joints() const noexcept { return n_; }
  const GripForces& grip_forces() const noexcept { return forces_; }
  const ServoConfig& config() const noexcept { return cfg_; }
  // Joints the image task uses (weight > 0), in the model's order.
  const JointVec& task_weights() const noexcept { return weights_; }

 private:
  // The parts of step(), in order: the measured state and its one forward-kinematics
  // pass into data_; the reference of the strategy (tracking, upward's held row, the
  // downward intercept), the grasp's check and the gain (Eq. 10 for the plane, the
  // exponential law's for the downward case); then the image law and its limits.
  bool measure(const FeaturesIn& f, const JointStateIn& js) noexcept;
  Reference tracking_reference(const FeaturesIn& f) noexcept;
  void aim_offset(Strategy strategy, Reference& ref) noexcept;
  CloseCheck close_check(const FeaturesIn& f, Strategy strategy, double err) const noexcept;
  double plane_gain(const JointStateIn& js) noexcept;
  void intercept_reference(const FeaturesIn& f, Reference& r) const noexcept;
  double downward_gain(double err, std::uint64_t image_ns) noexcept;
  void act(double k, const Reference& r, CommandOut& cmd, StatusOut& status) noexcept;

  void hold(CommandOut& command, StatusOut& status) noexcept;
  void fill_status(StatusOut& status) const noexcept;
  double phase_grip_force() const noexcept;
  // Time of a frame on the camera's clock: its sequence number times the frame period.
  std::uint64_t image_time_ns(const FeaturesIn& f) const noexcept {
    return f.frame_seq * static_cast<std::uint64_t>(dt_ * 1e9 + 0.5);
  }
  // Seconds since the grain's first frame on the camera's clock (the intercept's time).
  double plan_time(const FeaturesIn& f) const noexcept {
    const std::uint64_t t = image_time_ns(f);
    return t > first_ns_ ? static_cast<double>(t - first_ns_) * 1e-9 : 0.0;
  }

  ServoConfig cfg_;
  const model::RobotModel& robot_;
  const model::Camera& camera_;
  model::KinematicsWorkspace ws_;
  model::LinkIndex tip_;
  model::LinkIndex tool_;
  int n_;
  GripForces forces_;
  GripAccelLimiter limiter_;
  double dt_;

  JointVec weights_, speed_, accel_, rest_;
  JointLimits limits_;

  TaskMat j_;
  PinvWorkspace pinv_ws_;
  JointVec null_, qdot_, prev_;

  StrategyLogic strategy_;
  GraspMachine grasp_;
  Freshness freshness_;
  ImageRateEstimator rate_;
  InterceptPlanner intercept_;
  CycleData data_;
  bool tool_on_tip_chain_;  // the tip's pass gives the tool's pose too

  std::uint64_t trial_id_ = 0;
  bool have_ref_passive_ = false;
  double ref_passive_ = 0.0;
  bool have_v_lock_ = false;
  double v_lock_ = 0.0;
  bool have_down_gain_ = false;
  bool near_table_ = false;  // plane: the tip is low, the grip lightened for touchdown
  double down_gain_ = 0.0;
  bool have_first_ = false;  // downward: the first frame of the grain, the plan's t = 0
  std::uint64_t first_ns_ = 0;
  double tip_v0_ = 0.0;        // the tip's image row then (where it waits)
  double close_lead_s_ = 0.0;  // downward: from "close" to the arms touching the grain

  // Last cycle's outcome, for the status.
  Contact contact_ = Contact::kSoftFinger;
  double error_u_ = 0.0, error_v_ = 0.0, gain_ = 0.0;
  PinvReport pinv_report_;
  std::uint64_t stale_ = 0;
  std::uint64_t saturated_ = 0;
};

}  // namespace tweezers::servo
