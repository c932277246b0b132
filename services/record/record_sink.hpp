#pragma once
// The recorder's writer thread: pops slots from the RecordQueue in commit order and writes
// them to the McapWriter, closing a chunk once it fills or once its oldest message has
// waited max_chunk_age (so a slow topic reaches the disk too). A write failure (disk
// full) is kept and reported; the thread then keeps releasing slots so the takers drop
// and count instead of blocking.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_writer.hpp"
#include "services/record/record_queue.hpp"

namespace tweezers::record {

class RecordSink {
 public:
  RecordSink(McapWriter& writer, RecordQueue& queue, std::chrono::milliseconds max_chunk_age);
  ~RecordSink();
  RecordSink(const RecordSink&) = delete;
  RecordSink& operator=(const RecordSink&) = delete;

  void start();
  // Writes what is still queued, then stops the thread. The file stays open: the caller
  // closes the writer.
  void stop();

  std::uint64_t written() const noexcept { return written_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  std::string error() const;

 private:
  void run();
  McapWriter& writer_;
  RecordQueue& queue_;
  std::chrono::milliseconds max_chunk_age_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> failed_{0};
  mutable std::mutex error_mutex_;
  std::string error_;
  std::thread thread_;
};

}  // namespace tweezers::record
