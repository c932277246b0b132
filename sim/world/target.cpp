#include "sim/world/target.hpp"

#include <cmath>

namespace tweezers::sim {

namespace {

void slide(const TargetParams& params, TargetState& s, double dt) noexcept {
  s.v.z() = 0.0;
  s.p.z() = params.radius;
  const double speed = std::hypot(s.v.x(), s.v.y());
  const double decel = params.table_friction * params.gravity;
  if (speed <= decel * dt) {
    // Stops within this step: travel the remaining distance v^2 / (2 a), then rest.
    if (speed > 0.0) {
      const double dist = speed * speed / (2.0 * decel);
      s.p.x() += s.v.x() / speed * dist;
      s.p.y() += s.v.y() / speed * dist;
    }
    s.v.x() = 0.0;
    s.v.y() = 0.0;
    return;
  }
  const double ax = -decel * s.v.x() / speed;
  const double ay = -decel * s.v.y() / speed;
  s.p.x() += s.v.x() * dt + 0.5 * ax * dt * dt;
  s.p.y() += s.v.y() * dt + 0.5 * ay * dt * dt;
  s.v.x() += ax * dt;
  s.v.y() += ay * dt;
}

}  // namespace

void step_target(const TargetParams& params, TargetState& s, double dt) noexcept {
  if (s.on_table) {
    slide(params, s, dt);
    return;
  }
  const double g = params.gravity;
  s.p += s.v * dt;
  s.p.z() -= 0.5 * g * dt * dt;
  s.v.z() -= g * dt;
  if (params.table && s.p.z() < params.radius && s.v.z() < 0.0) {
    // Reflect the part of the step spent below the surface; a tiny bounce lands it.
    s.p.z() = params.radius + params.restitution * (params.radius - s.p.z());
    s.v.z() = -params.restitution * s.v.z();
    if (s.v.z() < params.rest_speed) {
      s.v.z() = 0.0;
      s.p.z() = params.radius;
      s.on_table = true;
    }
  }
}

double target_energy(const TargetParams& params, const TargetState& s) noexcept {
  return 0.5 * params.mass * s.v.squaredNorm() + params.mass * params.gravity * s.p.z();
}

}  // namespace tweezers::sim
