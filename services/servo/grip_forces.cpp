#include "services/servo/grip_forces.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace tweezers::servo {

namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

model::ToolLoad load_at(const ToolGeometry& t, const Eigen::Vector3d& accel,
                        const Eigen::Vector3d& tip_force) noexcept {
  return model::passive_joint_load(t.inertia, t.world_from_tool, t.grip_axis, accel, 0.0, kGravity,
                                   tip_force, t.tip_point);
}

// The worst F_t and the worst M_n over accelerations of magnitude a along the directions
// the tip moves in (the image plane x-z), taken separately: a conservative envelope.
model::ToolLoad worst_in_plane(const ToolGeometry& t, double a) noexcept {
  const std::array<Eigen::Vector3d, 5> dirs = {Eigen::Vector3d::Zero(), Eigen::Vector3d(a, 0, 0),
                                               Eigen::Vector3d(-a, 0, 0), Eigen::Vector3d(0, 0, a),
                                               Eigen::Vector3d(0, 0, -a)};
  model::ToolLoad worst;
  for (const auto& d : dirs) {
    const model::ToolLoad l = load_at(t, d, Eigen::Vector3d::Zero());
    worst.tangential_force = std::max(worst.tangential_force, l.tangential_force);
    if (l.normal_moment > worst.normal_moment) {
      worst.normal_moment = l.normal_moment;
      worst.signed_moment = l.signed_moment;
    }
  }
  return worst;
}

std::string describe(const char* what, const model::ToolLoad& l, double lo, double hi) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: F_t %.4g N, M_n %.4g N m; usable grip window (%.4g, %.4g) N",
                what, l.tangential_force, l.normal_moment, lo, hi);
  return buf;
}

double pick(const char* what, const model::ToolLoad& l, double lo, double hi, double margin) {
  const double a = lo * (1.0 + margin);
  const double b = hi * (1.0 - margin);
  if (!(a < b)) {
    throw GripError("servo grip: no grip force for " + describe(what, l, lo, hi) +
                    " after a margin of " + std::to_string(margin) +
                    " (check config/robot/tweezers.yaml and grip.* in the servo config)");
  }
  return 0.5 * (a + b);
}

}  // namespace

GripLoads grip_loads(const ToolGeometry& tool, const GripParams& p) noexcept {
  GripLoads l;
  l.air = worst_in_plane(tool, p.air_accel);
  l.plane_air = worst_in_plane(tool, p.plane_accel);
  l.touchdown = load_at(tool, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, p.touch_force));
  return l;
}

GripForces grip_forces(const model::GripModel& grip, const ToolGeometry& tool,
                       const GripParams& p) {
  GripForces f;
  f.loads = grip_loads(tool, p);
  const double preload = grip.spring.preload();

  const model::ForceWindow air = model::soft_finger_window(grip, f.loads.air);
  if (!air.exists)
    throw GripError("servo grip: the skin cannot hold soft-finger contact under " +
                    describe("air load", f.loads.air, air.lower, air.upper));
  // As firm as the open tips allow (not mid-window): the servo's acceleration limit
  // (grip_accel.hpp) spends the held moment, so every newton buys acceleration.
  const double air_upper = std::min(air.upper, preload);
  pick("soft-finger in the air", f.loads.air, air.lower, air_upper, p.margin);
  f.air = air_upper * (1.0 - p.margin);

  const model::ForceWindow before = model::soft_finger_window(grip, f.loads.plane_air);
  const model::ForceWindow touch = model::point_contact_window(grip, f.loads.touchdown);
  if (!before.exists || !touch.exists) {
    throw GripError("servo grip: no soft-finger-then-point window: " +
                    describe("before touchdown", f.loads.plane_air, before.lower, before.upper) +
                    "; " + describe("at touchdown", f.loads.touchdown, touch.lower, touch.upper));
  }
  f.plane = pick("soft-finger before and point contact at touchdown", f.loads.touchdown,
                 std::max(before.lower, touch.lower),
                 std::min({before.upper, touch.upper, preload}), p.margin);

  // Just past the force that shuts the tips: squeezing harder only adds impact on the
  // grain (flipping it was the paper's main failure) and load on the fingers.
  const double closed = grip.spring.closed_force();
  pick("closing the tips", f.loads.air, closed, grip.skin.max_force(), p.margin);
  f.close = closed * (1.0 + p.margin);
  return f;
}

}  // namespace tweezers::servo
