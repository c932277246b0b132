#include "services/record/record_sink.hpp"

#include <pthread.h>

#include <algorithm>

namespace tweezers::record {

namespace {

void release_slot(void* queue, const void* pin) noexcept {
  // The pin is the slot write_borrowed was given: the queue's own, lent as const.
  static_cast<RecordQueue*>(queue)->release(static_cast<Slot*>(const_cast<void*>(pin)));
}

}  // namespace

RecordSink::RecordSink(McapWriter& writer, RecordQueue& queue,
                       std::chrono::milliseconds max_chunk_age, ThreadPriority priority)
    : writer_(writer), queue_(queue), max_chunk_age_(max_chunk_age), priority_(priority) {
  writer_.set_release(&release_slot, &queue_);
}

RecordSink::~RecordSink() {
  stop();
}

void RecordSink::start() {
  thread_ = std::thread([this] { run(); });
}

void RecordSink::stop() {
  stop_.store(true);
  queue_.wake();
  if (thread_.joinable()) thread_.join();
}

std::string RecordSink::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

std::string RecordSink::priority_error() const {
  std::lock_guard lock(error_mutex_);
  return priority_error_;
}

void RecordSink::fail(const McapError& e) {
  std::lock_guard lock(error_mutex_);
  error_ = e.what();
  broken_ = true;
}

void RecordSink::write_one(Slot* s) {
  if (broken_) {
    failed_.fetch_add(1, std::memory_order_relaxed);
    queue_.release(s);
    return;
  }
  try {
    if (s->large) {
      // The writer releases the slot: once its chunk is written, or at once on a throw.
      writer_.write_borrowed(s->channel, s->sequence, s->log_time, s->publish_time, s->data.data(),
                             s->size, s);
    } else {
      writer_.write(s->channel, s->sequence, s->log_time, s->publish_time, s->data.data(), s->size);
      queue_.release(s);
    }
    written_.fetch_add(1, std::memory_order_relaxed);
  } catch (const McapError& e) {
    if (!s->large) queue_.release(s);
    failed_.fetch_add(1, std::memory_order_relaxed);
    fail(e);
  }
}

void RecordSink::adjust_priority() {
  if (!priority_.raise_when_behind) return;
  // Waiting slots, per class; a frame slot lent to the open chunk is not waiting.
  const std::size_t large = queue_.in_use(true) - std::min(queue_.in_use(true), writer_.borrowed());
  const std::size_t small = queue_.in_use(false);
  const auto over = [](std::size_t n, std::size_t total, std::size_t div) {
    return total > 0 && n * div > total;
  };
  const bool behind = over(large, queue_.total(true), 4) || over(small, queue_.total(false), 4);
  const bool caught_up =
      !over(large, queue_.total(true), 16) && !over(small, queue_.total(false), 16);
  if (!raised_ && behind) {
    raised_ = true;
    raises_.fetch_add(1, std::memory_order_relaxed);
    const std::string why = apply_to_this_thread({ThreadPriority::Kind::kNormal, 0, false});
    if (!why.empty()) {
      std::lock_guard lock(error_mutex_);
      priority_error_ = "raising to normal: " + why;
    }
  } else if (raised_ && caught_up) {
    raised_ = false;
    apply_to_this_thread(priority_);
  }
}

void RecordSink::run() {
  pthread_setname_np(pthread_self(), "record-writer");  // names it in top and /proc
  {
    const std::string why = apply_to_this_thread(priority_);
    std::lock_guard lock(error_mutex_);
    priority_error_ = why;
  }
  using clock = std::chrono::steady_clock;
  clock::time_point chunk_opened{};
  while (true) {
    Slot* s = queue_.pop(std::chrono::milliseconds(20));
    if (s == nullptr && stop_.load()) break;
    if (s != nullptr) {
      if (!broken_ && !writer_.chunk_open()) chunk_opened = clock::now();
      write_one(s);
    }
    adjust_priority();
    if (!broken_ && writer_.chunk_open() && clock::now() - chunk_opened > max_chunk_age_) {
      try {
        writer_.flush_chunk();
      } catch (const McapError& e) {
        fail(e);
      }
    }
  }
  if (broken_) return;
  try {
    writer_.flush_chunk();
  } catch (const McapError& e) {
    fail(e);
  }
}

}  // namespace tweezers::record
