#include "runtime/deadlines.hpp"

#include "runtime/role.hpp"

namespace tweezers::runtime {

std::optional<std::chrono::nanoseconds> deadline_for(const std::string& topic,
                                                     const DeadlinePolicy& p) {
  if (p.camera_rate_hz <= 0.0) return std::nullopt;
  auto periods_of = [&](double rate_hz) {
    return std::chrono::nanoseconds(static_cast<long long>(p.periods * 1e9 / rate_hz));
  };
  if (topic == topics::kFrame || topic == topics::kFeatures || topic == topics::kJointCommand) {
    return periods_of(p.camera_rate_hz);
  }
  if (topic == topics::kJointState) return periods_of(p.state_rate_hz);
  return std::nullopt;
}

}  // namespace tweezers::runtime
