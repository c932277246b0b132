#include "services/trials/timer_floor.hpp"

#include "common/clock.hpp"
#include "runtime/loop.hpp"

namespace tweezers::trials {

TimerFloor::TimerFloor(int fifo_priority, common::Logger& log) {
  // Reserved up front: the loop allocates nothing while it measures.
  late_us_.reserve(1 << 20);
  thread_ = std::thread([this, fifo_priority, &log] { run(fifo_priority, log); });
}

TimerFloor::~TimerFloor() {
  stop();
}

void TimerFloor::stop() {
  done_.store(true);
  if (thread_.joinable()) thread_.join();
}

void TimerFloor::run(int fifo_priority, common::Logger& log) {
  if (fifo_priority > 0 && runtime::apply_realtime({.fifo_priority = fifo_priority}, log)) {
    priority_.store(fifo_priority);
  }
  constexpr std::uint64_t kPeriodNs = 1'000'000;
  std::uint64_t next = common::monotonic_ns() + kPeriodNs;
  while (!done_.load() && late_us_.size() < late_us_.capacity()) {
    common::sleep_until_ns(next);
    const std::uint64_t now = common::monotonic_ns();
    late_us_.push_back(static_cast<double>(now - next) / 1e3);
    wake_ups_.store(late_us_.size());
    next += kPeriodNs;
    if (now > next) next = now + kPeriodNs;
  }
}

}  // namespace tweezers::trials
