#include "services/monitor/timer_floor.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/clock.hpp"

namespace tweezers::monitor {

TimerFloor measure_timer_floor(std::chrono::nanoseconds period, int samples) {
  if (period.count() <= 0) throw std::invalid_argument("timer floor: the period must be > 0");
  if (samples < 10) throw std::invalid_argument("timer floor: at least 10 samples");
  const auto step = static_cast<std::uint64_t>(period.count());
  std::vector<std::uint64_t> late(static_cast<std::size_t>(samples));
  std::uint64_t next = common::monotonic_ns() + step;
  for (auto& l : late) {
    common::sleep_until_ns(next);
    const std::uint64_t now = common::monotonic_ns();
    l = now > next ? now - next : 0;
    next += step;
    if (now > next) next = now + step;  // a stall: the next wake-up from now, not a burst
  }
  std::sort(late.begin(), late.end());
  TimerFloor f;
  f.samples = late.size();
  f.p50_ns = late[late.size() / 2];
  f.p99_ns = late[std::min(late.size() - 1, late.size() * 99 / 100)];
  f.max_ns = late.back();
  return f;
}

TimerFloor measure_timer_floor(std::chrono::nanoseconds period, int samples, int fifo_priority) {
  TimerFloor f;
  std::exception_ptr error;
  std::thread t([&] {
    sched_param p{};
    p.sched_priority = fifo_priority;
    const bool fifo =
        fifo_priority > 0 && pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    try {
      f = measure_timer_floor(period, samples);
    } catch (...) {
      error = std::current_exception();
    }
    f.fifo_priority = fifo ? fifo_priority : 0;
  });
  t.join();
  if (error) std::rethrow_exception(error);
  return f;
}

}  // namespace tweezers::monitor
