#pragma once
// The pipeline's one time base, chosen once per process by $TWEEZERS_CLOCK (DESIGN.md
// section 5, docs/deployment.md "Clocks across hosts"):
//   monotonic (default)  CLOCK_MONOTONIC: never steps, but each machine counts from its own
//                        boot, so stamps compare only between processes on one host.
//   tai                  CLOCK_TAI: CLOCK_REALTIME plus the kernel's TAI offset. PTP
//                        (ptp4l + phc2sys) keeps CLOCK_REALTIME, hence CLOCK_TAI, equal
//                        across the hosts of a cell, and TAI has no leap-second jumps.
// Every stamp, freshness check and absolute sleep goes through this header, so the
// processes of a cell agree as long as they all run with the same value. The name
// monotonic_ns() is kept from the single-host days (many branches call it): read it as
// "now on the pipeline's time base".
#include <cstdint>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tweezers::common {

enum class TimeBase { kMonotonic, kTai };

class ClockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "monotonic" or "tai"; nullopt for anything else.
std::optional<TimeBase> parse_time_base(std::string_view text) noexcept;
const char* time_base_name(TimeBase base) noexcept;
clockid_t clock_id(TimeBase base) noexcept;

// $TWEEZERS_CLOCK; unset or empty means monotonic. Throws ClockError naming the value.
TimeBase time_base_from_env();

// The process's time base: $TWEEZERS_CLOCK read on the first call, fixed from then on. A
// bad value ends the process there (message on stderr, exit 2); Cli::parse calls this,
// so every tool stops at start-up rather than in the middle of a run.
TimeBase process_time_base() noexcept;

inline clockid_t process_clock_id() noexcept {
  static const clockid_t id = clock_id(process_time_base());
  return id;
}

inline std::uint64_t now_ns(TimeBase base) noexcept {
  timespec ts{};
  clock_gettime(clock_id(base), &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

// Now on the process's time base (see the top of this file).
inline std::uint64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(process_clock_id(), &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

inline timespec to_timespec(std::uint64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000ULL);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000ULL);
  return ts;
}

// Sleeps until an absolute time on the given clock (restarting on signals).
inline void sleep_until_ns(clockid_t clock, std::uint64_t deadline_ns) noexcept {
  const timespec ts = to_timespec(deadline_ns);
  while (clock_nanosleep(clock, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

// Sleeps until an absolute time on the process's time base.
inline void sleep_until_ns(std::uint64_t deadline_ns) noexcept {
  sleep_until_ns(process_clock_id(), deadline_ns);
}

}  // namespace tweezers::common
