#include "services/servo/config.hpp"

#include <cstdio>

#include <filesystem>

#include "common/config.hpp"

namespace tweezers::servo {

namespace {

using common::Bounds;
using common::ConfigMap;

constexpr Bounds kPositive{.min = 0.0, .min_exclusive = true};
constexpr Bounds kNonNegative{.min = 0.0};
constexpr Bounds kFraction{.min = 0.0, .max = 1.0, .min_exclusive = true};

std::string resolve(const ConfigMap& m, const std::string& key) {
  const std::string p = m.string(key);
  if (p.empty()) m.fail(key, "empty path");
  const std::filesystem::path path(p);
  return path.is_absolute() ? p : (std::filesystem::path(m.directory()) / path).string();
}

Strategy parse_strategy(const std::string& s) {
  if (s == "plane") return Strategy::kPlane;
  if (s == "upward") return Strategy::kUpward;
  if (s == "downward") return Strategy::kDownward;
  return Strategy::kNone;  // "auto"
}

std::uint64_t ms_to_ns(double ms) {
  return static_cast<std::uint64_t>(ms * 1e6);
}

// Fresh means a few frame periods old at most: a servo that acts on older features
// steers to where the grain was, and holds only long after the camera stopped.
constexpr double kMaxFreshnessPeriods = 5.0;

void check_freshness(const ConfigMap& root, const ConfigMap& fr, double rate_hz) {
  const double limit_ms = kMaxFreshnessPeriods * 1e3 / rate_hz;
  for (const char* key : {"max_feature_age_ms", "max_joint_age_ms"}) {
    const double ms = fr.number(key, kPositive);
    if (ms <= limit_ms) continue;
    char what[256];
    std::snprintf(what, sizeof what,
                  "%g ms is more than %g periods of frame_rate_hz (%g Hz, %s: %g ms)", ms,
                  kMaxFreshnessPeriods, rate_hz, root.where("frame_rate_hz").c_str(), limit_ms);
    fr.fail(key, what);
  }
}

// The model files, the control law and the joints it moves, and the limits on them.
void read_law(const ConfigMap& root, ServoConfig& c) {
  const ConfigMap model = root.map("model");
  c.urdf_path = resolve(model, "urdf");
  c.camera_path = resolve(model, "camera");
  c.tool_path = resolve(model, "tool");
  c.tip_link = model.string("tip_link");
  c.tool_link = model.string("tool_link");

  const ConfigMap law = root.map("law");
  c.gain = law.number("gain", kPositive);
  c.feedforward = law.boolean("feedforward");

  c.task_joints = root.strings("task_joints");
  c.task_joints_where = root.where("task_joints");
  if (c.task_joints.empty()) root.fail("task_joints", "at least one joint must move the tip");
  const ConfigMap posture = root.map("posture");
  c.posture_where = root.where("posture");
  for (const std::string& joint : posture.keys()) {
    c.posture.push_back({joint, posture.number(joint)});
  }

  const ConfigMap pinv = root.map("pseudo_inverse");
  c.pinv.epsilon = pinv.number("epsilon_px_s", kPositive);
  c.pinv.lambda_max = pinv.number("lambda_max_px_s", kNonNegative);

  const ConfigMap ns = root.map("null_space");
  c.null_space.posture_gain = ns.number("posture_gain", kNonNegative);
  c.null_space.limit_gain = ns.number("limit_gain", kNonNegative);
  c.null_space.limit_margin = ns.number("limit_margin", {.min = 0.0, .max = 0.5});

  const ConfigMap lim = root.map("limits");
  c.speed_fraction = lim.number("speed_fraction", kFraction);
  c.accel_time_s = lim.number("accel_time_s", kPositive);
  c.grip_moment_fraction = lim.number("grip_moment_fraction", kFraction);
}

// How the servo picks its strategy, and the plane strategy's gains and geometry.
void read_strategy(const ConfigMap& root, ServoConfig& c) {
  const ConfigMap st = root.map("strategy");
  c.strategy_table_clearance_m = st.number("table_clearance_m", kNonNegative);
  c.strategy.fixed = parse_strategy(st.choice("mode", {"auto", "plane", "upward", "downward"}));
  c.strategy.detect_frames = static_cast<int>(st.integer("detect_frames", {.min = 1, .max = 100}));
  c.strategy.vertical_speed = st.number("vertical_speed_px_s", kPositive);
  c.strategy.phase2_speed = st.number("phase2_speed_px_s", kPositive);

  const ConfigMap pl = root.map("plane");
  c.plane.a = pl.number("a", kNonNegative);
  c.plane.b = pl.number("b_px_per_m", kPositive);
  c.plane.k_min = pl.number("k_min", kPositive);
  c.plane.k_max = pl.number("k_max", kPositive);
  if (c.plane.k_min > c.plane.k_max) pl.fail("k_min", "k_min is larger than k_max");
  if (c.gain < c.plane.k_min || c.gain > c.plane.k_max) {
    pl.fail("k_min", "law.gain must lie within [k_min, k_max]");
  }
  c.rate.min_motion = pl.number("min_motion_m", kPositive);
  c.touch_height_m = pl.number("touch_height_m", kNonNegative);
  c.plane_touchdown = pl.boolean("touchdown");
  c.plane_touch_depth_m = pl.number("touch_depth_m", {.min = 0.0, .max = 0.005});
  c.plane_below_centre_m = pl.number("below_centre_m", {.min = 0.0, .max = 0.05});
  c.plane_jaw_reach_m = pl.number("jaw_reach_m", {.min = 0.0, .max = 0.1});
  c.rate.smoothing = pl.number("smoothing", kFraction);
}

// The downward strategy's interception.
void read_downward(const ConfigMap& dn, ServoConfig& c) {
  c.downward_closing_s = dn.number("closing_time_s", kNonNegative);
  c.downward_k_min = dn.number("k_min", kPositive);
  c.downward_k_max = dn.number("k_max", kPositive);
  if (c.downward_k_min > c.downward_k_max) dn.fail("k_min", "k_min is larger than k_max");
  c.downward_meet_margin_px = dn.number("meet_margin_px", kNonNegative);
  c.downward_tip_accel = dn.number("tip_accel_m_s2", kPositive);
  c.downward_tip_speed = dn.number("tip_speed_m_s", kPositive);
  c.downward_rise_px = dn.number("rise_px", kNonNegative);
  c.downward_squeeze_rate = dn.number("squeeze_rate_n_s", kPositive);
  c.downward_grain_diameter = dn.number("grain_diameter_m", kPositive);
  c.downward_jaw_point_m = dn.number("jaw_point_m", kNonNegative);
  c.downward_close_within_px = dn.number("close_within_px", kPositive);
}

// When a grasp closes, holds or gives up, and how hard the grip squeezes.
void read_grasp(const ConfigMap& root, ServoConfig& c) {
  const ConfigMap gr = root.map("grasp");
  c.grasp.timeout_s = gr.number("timeout_s", kPositive);
  c.grasp.lost_s = gr.number("lost_s", kPositive);
  c.grasp.on_target_px = gr.number("on_target_px", kPositive);
  c.grasp.relative_speed_px_s = gr.number("relative_speed_px_s", kPositive);
  c.grasp.close_time_s = gr.number("close_time_s", kPositive);
  c.grasp.settle_speed = gr.number("settle_speed_m_s", kPositive);
  c.grasp.min_hold_gap = gr.number("min_hold_gap_m", kNonNegative);
  c.grasp.verify_time_s = gr.number("verify_time_s", kNonNegative);
  c.grasp.hold_px = gr.number("hold_px", kPositive);

  const ConfigMap gp = root.map("grip");
  c.grip.air_accel = gp.number("air_accel_m_s2", kNonNegative);
  c.grip.plane_accel = gp.number("plane_accel_m_s2", kNonNegative);
  c.grip.touch_force = gp.number("touch_force_n", kPositive);
  c.grip.margin = gp.number("margin", {.min = 0.0, .max = 1.0, .max_exclusive = true});
}

}  // namespace

ServoConfig load_servo_config(const ConfigMap& root) {
  ServoConfig c;
  c.source = root.file();
  const double rate = root.number("frame_rate_hz", {.min = 1.0, .max = 100000.0});
  c.frame_period_s = 1.0 / rate;
  read_law(root, c);
  const ConfigMap fr = root.map("freshness");
  c.freshness.max_feature_age_ns = ms_to_ns(fr.number("max_feature_age_ms", kPositive));
  c.freshness.max_joint_age_ns = ms_to_ns(fr.number("max_joint_age_ms", kPositive));
  check_freshness(root, fr, rate);
  read_strategy(root, c);
  const ConfigMap dn = root.map("downward");
  read_downward(dn, c);
  read_grasp(root, c);
  if (c.downward_closing_s >= c.grasp.timeout_s) {
    dn.fail("closing_time_s", "must be shorter than grasp.timeout_s");
  }
  c.contact_angle_tol = root.map("contact").number("angle_tol_rad", kPositive);
  root.finish();
  return c;
}

ServoConfig load_servo_config_file(const std::string& path) {
  return load_servo_config(ConfigMap::load_file(path));
}

}  // namespace tweezers::servo
