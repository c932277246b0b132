#include "sim/world/actuator.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::sim {

int step_actuators(std::span<const ActuatorLimit> limits, double time_constant_s,
                   std::span<const double> qdot_cmd, std::span<double> q, std::span<double> qdot,
                   double dt) noexcept {
  int saturated = 0;
  // Exact discretisation of the first-order lag, stable for any dt / tau.
  const double blend = time_constant_s > 0.0 ? 1.0 - std::exp(-dt / time_constant_s) : 1.0;
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const ActuatorLimit& lim = limits[i];
    const double want = std::clamp(qdot_cmd[i], -lim.velocity, lim.velocity);
    if (want != qdot_cmd[i]) ++saturated;
    const double max_dv = lim.accel * dt;
    const double dv = std::clamp((want - qdot[i]) * blend, -max_dv, max_dv);
    const double v0 = qdot[i];
    double v1 = v0 + dv;
    double next = q[i] + 0.5 * (v0 + v1) * dt;
    if (next <= lim.lower) {
      next = lim.lower;
      v1 = std::max(v1, 0.0);
    } else if (next >= lim.upper) {
      next = lim.upper;
      v1 = std::min(v1, 0.0);
    }
    q[i] = next;
    qdot[i] = v1;
  }
  return saturated;
}

}  // namespace tweezers::sim
