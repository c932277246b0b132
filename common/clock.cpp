#include "common/clock.hpp"

#include <cstdio>
#include <cstdlib>

namespace tweezers::common {

std::optional<TimeBase> parse_time_base(std::string_view text) noexcept {
  if (text == "monotonic") return TimeBase::kMonotonic;
  if (text == "tai") return TimeBase::kTai;
  return std::nullopt;
}

const char* time_base_name(TimeBase base) noexcept {
  return base == TimeBase::kTai ? "tai" : "monotonic";
}

clockid_t clock_id(TimeBase base) noexcept {
  return base == TimeBase::kTai ? CLOCK_TAI : CLOCK_MONOTONIC;
}

TimeBase time_base_from_env() {
  const char* env = std::getenv("TWEEZERS_CLOCK");
  if (env == nullptr || *env == '\0') return TimeBase::kMonotonic;
  if (const auto base = parse_time_base(env)) return *base;
  throw ClockError(std::string("$TWEEZERS_CLOCK='") + env +
                   "' is not one of monotonic (one host), tai (hosts under PTP)");
}

TimeBase process_time_base() noexcept {
  static const TimeBase base = [] {
    try {
      return time_base_from_env();
    } catch (const ClockError& e) {
      // No stamp may be taken on a guessed clock; _Exit because other threads may run.
      std::fprintf(stderr, "tweezers: %s\n", e.what());
      std::_Exit(2);
    }
  }();
  return base;
}

}  // namespace tweezers::common
