#pragma once
// Fast DDS's housekeeping threads at normal scheduling in a real-time process.
//
// A participant starts its own threads when it is created: the timed-event thread (deadline,
// liveliness and heartbeat timers) and the transports' receive threads. They inherit the
// creating thread's scheduling, so in a process the launcher made SCHED_FIFO they would run
// at the pipeline's priority. The event thread wakes on every sample of a topic with a
// deadline (each write and each take restarts a timer), thousands of times a second per
// node at 500 fps, and at FIFO 90 it would pre-empt the next stage of the frame on the
// other core (docs/design/real-time-scheduling.md). Fast DDS 2.9 has no thread-settings
// QoS (2.12 does), so the creating thread drops to normal scheduling while the participant
// is made; the readers' data-sharing threads, where the nodes' work runs (Reader::on_data),
// are created later and keep the real-time policy, and the transport receive threads get
// it back once the participant exists (receive_threads.hpp, --dds-threads receive).
#include <sched.h>

namespace tweezers::runtime {

// Scoped: while alive, the calling thread runs SCHED_OTHER (if it was SCHED_FIFO or
// SCHED_RR); the old policy and priority come back when it goes. A no-op otherwise.
class NormalSchedulingScope {
 public:
  NormalSchedulingScope() noexcept;
  ~NormalSchedulingScope();
  NormalSchedulingScope(const NormalSchedulingScope&) = delete;
  NormalSchedulingScope& operator=(const NormalSchedulingScope&) = delete;

  // Whether the thread was real-time and was moved (for tests and logs).
  bool dropped() const noexcept { return dropped_; }

 private:
  int policy_ = SCHED_OTHER;
  sched_param param_{};
  bool dropped_ = false;
};

}  // namespace tweezers::runtime
