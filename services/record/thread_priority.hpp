#pragma once
// The scheduling of a recorder thread, by name: the writer thread does the file work
// (a kernel copy of every byte into the page cache), which must not take CPU from the
// pipeline, so by default it runs SCHED_IDLE: only when no normal thread wants the CPU.
// Its queue is lock-free (record_queue.hpp), so its being pre-empted never holds up the
// delivery threads; frames that find no slot are dropped and counted.
//
//   "auto"    SCHED_IDLE, raised to normal while the queue backs up (RecordSink): the
//             lowest priority that keeps up on a machine that is busy with more than the
//             pipeline
//   "idle"    SCHED_IDLE
//   "nice:N"  SCHED_OTHER at nice N (-20..19; below 0 needs CAP_SYS_NICE)
//   "normal"  SCHED_OTHER at nice 0
#include <string>

namespace tweezers::record {

struct ThreadPriority {
  enum class Kind { kNormal, kIdle, kNice } kind = Kind::kIdle;
  int nice = 0;
  bool raise_when_behind = true;  // "auto"
};

// Throws std::invalid_argument naming the text when it is none of the above.
ThreadPriority parse_thread_priority(const std::string& text);
std::string to_string(const ThreadPriority& p);
// Applies p to the calling thread; "" on success, else what failed (errno's text).
std::string apply_to_this_thread(const ThreadPriority& p) noexcept;

}  // namespace tweezers::record
