#pragma once
// The recorder's writer thread: pops slots from the RecordQueue in commit order and writes
// them to the McapWriter, closing a chunk once it fills or once its oldest message has
// waited max_chunk_age (so a slow topic reaches the disk too). A frame's slot is lent to
// the writer (write_borrowed) and comes back to the queue once its chunk is written, so
// its bytes go from the slot to the kernel with no copy in between. A write failure (disk
// full) is kept and reported; the thread then keeps releasing slots so the takers drop
// and count instead of blocking. The thread runs at the given priority (by default
// "auto", thread_priority.hpp): SCHED_IDLE, raised to normal while more than a quarter
// of either slot class waits for it, back to SCHED_IDLE once less than a sixteenth does.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_writer.hpp"
#include "services/record/record_queue.hpp"
#include "services/record/thread_priority.hpp"

namespace tweezers::record {

class RecordSink {
 public:
  RecordSink(McapWriter& writer, RecordQueue& queue, std::chrono::milliseconds max_chunk_age,
             ThreadPriority priority = {});
  ~RecordSink();
  RecordSink(const RecordSink&) = delete;
  RecordSink& operator=(const RecordSink&) = delete;

  void start();
  // Writes what is still queued and the open chunk (so no slot stays lent to the
  // writer), then stops the thread. The file stays open: the caller closes the writer.
  void stop();

  std::uint64_t written() const noexcept { return written_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  std::string error() const;
  // Why the thread could not take its priority ("" when it did); it then ran normal.
  std::string priority_error() const;
  // Times "auto" raised the thread to normal because the queue backed up.
  std::uint64_t priority_raises() const noexcept { return raises_.load(std::memory_order_relaxed); }

 private:
  void run();
  void write_one(Slot* s);
  void fail(const McapError& e);
  void adjust_priority();
  bool raised_ = false;  // the writer thread's own
  std::atomic<std::uint64_t> raises_{0};
  McapWriter& writer_;
  RecordQueue& queue_;
  std::chrono::milliseconds max_chunk_age_;
  ThreadPriority priority_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> failed_{0};
  bool broken_ = false;  // the writer thread's own
  mutable std::mutex error_mutex_;
  std::string error_;
  std::string priority_error_;
  std::thread thread_;
};

}  // namespace tweezers::record
