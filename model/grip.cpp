#include "model/grip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tweezers::model {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTorsion = 3.0 * M_PI / 16.0;  // as finger_skin.hpp

// F_t / mu_ts, with a non-positive mu holding no tangential load at all.
double slip_force(double tangential_force, double mu_ts) noexcept {
  if (mu_ts > 0.0) return tangential_force / mu_ts;
  return tangential_force > 0.0 ? kInf : 0.0;
}
}  // namespace

ToolLoad passive_joint_load(const ToolInertia& tool, const Eigen::Isometry3d& world_from_tool,
                            const Eigen::Vector3d& grip_axis_world,
                            const Eigen::Vector3d& grip_accel, double angular_accel,
                            const Eigen::Vector3d& gravity, const Eigen::Vector3d& tip_force,
                            const Eigen::Vector3d& tip_point) noexcept {
  const Eigen::Vector3d n = grip_axis_world.normalized();
  const Eigen::Vector3d origin = world_from_tool.translation();
  const Eigen::Vector3d r_com = world_from_tool.linear() * tool.com;
  const Eigen::Vector3d r_tip = tip_point - origin;
  // The COM's acceleration: the grip's plus the tangential part of the tool's own turn.
  const Eigen::Vector3d a_com = grip_accel + angular_accel * n.cross(r_com);
  const Eigen::Vector3d force = tool.mass * (a_com - gravity) - tip_force;
  const double moment = tool.inertia_about_axis * angular_accel +
                        n.dot(r_com.cross(tool.mass * (grip_accel - gravity))) -
                        n.dot(r_tip.cross(tip_force));
  ToolLoad load;
  load.tangential_force = (force - force.dot(n) * n).norm();
  load.normal_moment = std::abs(moment);
  load.signed_moment = moment;
  return load;
}

double turning_force(const FingerSkin& skin, double mu_ts, double normal_moment) noexcept {
  if (!(normal_moment > 0.0)) return 0.0;
  if (!(mu_ts > 0.0)) return kInf;
  const double a = skin.radius();
  const double e_over_b = skin.youngs_modulus() / skin.thickness();
  // Held moment as a function of deformation: mu_r(d) F(d), rising with d on the
  // physical branch, so bisection on d finds where it reaches M_n.
  const auto held = [&](double d) {
    const double force = e_over_b * M_PI * (a - d) * d * d;
    return kTorsion * mu_ts * std::sqrt(a * a - (a - d) * (a - d)) * force;
  };
  double lo = 0.0;
  double hi = skin.max_deformation();
  if (held(hi) <= normal_moment) return kInf;
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (held(mid) < normal_moment) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return e_over_b * M_PI * (a - hi) * hi * hi;
}

GripAnalysis analyze_grip(const GripModel& grip, double normal_force,
                          const ToolLoad& load) noexcept {
  GripAnalysis r;
  r.normal_force = normal_force;
  r.tip_opening = grip.spring.opening(normal_force);
  const double d = grip.skin.deformation_or_nan(normal_force);
  if (std::isnan(d)) return r;  // valid = false, state sliding: nothing can be said
  r.valid = true;
  r.deformation = d;
  r.contact_radius = grip.skin.contact_radius_or_nan(d);
  r.mu_rs = kTorsion * grip.friction.mu_ts * r.contact_radius;
  r.mu_rd = kTorsion * grip.friction.mu_td * r.contact_radius;
  r.max_tangential = grip.friction.mu_ts * normal_force;
  r.max_moment = r.mu_rs * normal_force;
  r.state = classify_contact(load.tangential_force, normal_force, load.normal_moment,
                             grip.friction.mu_ts, r.mu_rs);
  return r;
}

ForceWindow point_contact_window(const GripModel& grip, const ToolLoad& load) noexcept {
  ForceWindow w;
  w.lower = slip_force(load.tangential_force, grip.friction.mu_ts);
  w.upper = std::min(turning_force(grip.skin, grip.friction.mu_ts, load.normal_moment),
                     grip.skin.max_force());
  w.exists = w.lower < w.upper;
  return w;
}

ForceWindow soft_finger_window(const GripModel& grip, const ToolLoad& load) noexcept {
  ForceWindow w;
  w.lower = std::max(slip_force(load.tangential_force, grip.friction.mu_ts),
                     turning_force(grip.skin, grip.friction.mu_ts, load.normal_moment));
  w.upper = grip.skin.max_force();
  w.exists = w.lower < w.upper;
  return w;
}

}  // namespace tweezers::model
