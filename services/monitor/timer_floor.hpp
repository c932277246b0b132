#pragma once
// The timer floor: how late this process's timers wake on this machine, measured as the
// nodes' loops sleep (absolute clock_nanosleep on the process's time base). A deadline
// miss late by no more than this is within what the OS timers resolve, and is not taken
// as lateness of the cell.
#include <chrono>
#include <cstdint>

namespace tweezers::monitor {

struct TimerFloor {
  std::uint64_t samples = 0;
  std::uint64_t p50_ns = 0;
  std::uint64_t p99_ns = 0;
  std::uint64_t max_ns = 0;
  int fifo_priority = 0;  // the SCHED_FIFO priority it was measured at (0: normal)
};

// Sleeps `samples` times to the next multiple of period and records each wake-up's
// lateness (takes about samples * period). Throws std::invalid_argument for a zero period
// or fewer than 10 samples.
TimerFloor measure_timer_floor(std::chrono::nanoseconds period, int samples);
// The same in a thread of its own at SCHED_FIFO fifo_priority, so what is measured is the
// timers' resolution and not the other threads' load (a machine's stalls still show, as
// they do to every thread); at normal priority when that is refused (fifo_priority 0 in
// the result).
TimerFloor measure_timer_floor(std::chrono::nanoseconds period, int samples, int fifo_priority);

}  // namespace tweezers::monitor
