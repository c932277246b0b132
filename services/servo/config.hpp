#pragma once
// The servo's configuration (config/services/servo.yaml), read once and validated into
// an immutable struct; the control step never re-checks it. Joint names are checked
// against the robot model when the Controller is built (they need the model), with the
// file position kept here for the message.
#include <string>
#include <vector>

#include "services/servo/freshness.hpp"
#include "services/servo/gain.hpp"
#include "services/servo/grasp.hpp"
#include "services/servo/null_space.hpp"
#include "services/servo/pseudo_inverse.hpp"
#include "services/servo/strategy.hpp"

namespace tweezers::common {
class ConfigMap;
}

namespace tweezers::servo {

struct JointValue {
  std::string joint;
  double value = 0.0;
};

// Loads on the tool the grip forces are computed for (Sec. III-A).
struct GripParams {
  double air_accel = 0.0;    // [m/s^2]: largest grip acceleration in the air cases
  double plane_accel = 0.0;  // [m/s^2]: largest grip acceleration approaching the table
  double touch_force = 0.0;  // [N]: table reaction at the tip at touchdown
  double margin = 0.0;       // relative margin kept from each bound of a force window
};

struct ServoConfig {
  std::string source;  // file the config came from, for messages
  double frame_period_s = 0.0;

  // Model files, resolved against the config file's folder.
  std::string urdf_path;
  std::string camera_path;
  std::string tool_path;
  std::string tip_link;
  std::string tool_link;  // the link after the passive joint (the tweezers)

  double gain = 0.0;  // k of Eq. 8 [1/s]
  bool feedforward = true;

  std::vector<std::string> task_joints;  // joints that move the tip for the image task
  std::string task_joints_where;
  std::vector<JointValue> posture;  // rest posture of the task joints
  std::string posture_where;

  PinvParams pinv;
  NullSpaceParams null_space;
  double speed_fraction = 0.0;        // of each joint's URDF velocity limit
  double accel_time_s = 0.0;          // time to reach full speed: accel limit = speed / this
  double grip_moment_fraction = 0.0;  // share of the held moment the hand's acceleration may use
  double touch_height_m = 0.0;  // plane: tip height under which the grip lightens to point contact
  // Plane touchdown (jaw_aim.hpp): the tip point aimed touch_depth_m below the table's
  // surface and the jaw line below_centre_m under the grain's centre, at most jaw_reach_m
  // behind the tip point; off, the tip point itself is aimed at the grain's centre.
  bool plane_touchdown = false;
  double plane_touch_depth_m = 0.0;
  double plane_below_centre_m = 0.0;  // the jaw line this far under the grain's centre
  double plane_jaw_reach_m = 0.0;

  FreshnessParams freshness;
  StrategyParams strategy;  // air_row_px is set by the Controller (camera model)
  // A slow grain whose centre is this far above resting on the table (z = grain radius)
  // is in the air: the downward case (0: off).
  double strategy_table_clearance_m = 0.0;
  Eq10Params plane;
  RateEstimatorParams rate;
  double downward_closing_s = 0.0;  // time reserved at the end of the budget to close
  double downward_k_min = 0.0;
  double downward_k_max = 0.0;
  double downward_meet_margin_px = 0.0;  // meeting row this far above the image bottom (0: off)
  double downward_tip_accel = 0.0;       // [m/s^2]: the tip's acceleration the plan counts on
  double downward_tip_speed = 0.0;       // [m/s]: and its top downward speed
  double downward_rise_px = 0.0;         // [px]: the tips first rise this far
  // Closing ahead of the meeting: the thumbs' squeeze rate and the grain's size give the
  // time from "close" to the arms touching the grain.
  double downward_squeeze_rate = 0.0;     // [N/s]
  double downward_grain_diameter = 0.0;   // [m]
  double downward_close_within_px = 0.0;  // [px]: closes when predicted this near at touch
  double downward_jaw_point_m = 0.0;      // [m]: the grain is aimed this far behind the tip point
  GraspParams grasp;
  GripParams grip;
  double contact_angle_tol = 0.0;  // [rad]: passive-angle change that means point contact
};

// Reads and validates; throws common::ConfigError naming file, line and key. Calls
// finish() on the map, so an unknown key is an error.
ServoConfig load_servo_config(const common::ConfigMap& root);
ServoConfig load_servo_config_file(const std::string& path);

}  // namespace tweezers::servo
