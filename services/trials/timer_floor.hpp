#pragma once
// The timer floor of a real-time run: a plain 1 kHz sleep loop in a thread of its own
// beside the trials, whose lateness is the floor under any deadline figure on this
// machine. It runs SCHED_FIFO at the pipeline's top priority when it may, so it measures
// what the pipeline's threads can expect (floor_priority.hpp).
#include <atomic>
#include <thread>
#include <vector>

#include "common/log.hpp"
#include "common/stats.hpp"

namespace tweezers::trials {

class TimerFloor {
 public:
  // Starts the loop; fifo_priority 0 keeps normal scheduling.
  TimerFloor(int fifo_priority, common::Logger& log);
  ~TimerFloor();
  TimerFloor(const TimerFloor&) = delete;
  TimerFloor& operator=(const TimerFloor&) = delete;

  // Ends the loop (it stops by itself once its preallocated samples are full).
  void stop();
  // Lateness of each wake-up in microseconds; after stop().
  common::Summary lateness_us() const { return common::summarize(late_us_); }
  // Wake-ups measured so far (safe to read while the loop runs).
  std::size_t wake_ups() const { return wake_ups_.load(); }
  // The SCHED_FIFO priority the loop got: 0 when normal scheduling was asked or refused.
  int priority() const { return priority_.load(); }

 private:
  void run(int fifo_priority, common::Logger& log);
  std::vector<double> late_us_;
  std::atomic<bool> done_{false};
  std::atomic<int> priority_{0};
  std::atomic<std::size_t> wake_ups_{0};
  std::thread thread_;
};

}  // namespace tweezers::trials
