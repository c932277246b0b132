#include "services/record/record_sink.hpp"

namespace tweezers::record {

RecordSink::RecordSink(McapWriter& writer, RecordQueue& queue,
                       std::chrono::milliseconds max_chunk_age)
    : writer_(writer), queue_(queue), max_chunk_age_(max_chunk_age) {}

RecordSink::~RecordSink() {
  stop();
}

void RecordSink::start() {
  thread_ = std::thread([this] { run(); });
}

void RecordSink::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::string RecordSink::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void RecordSink::run() {
  using clock = std::chrono::steady_clock;
  clock::time_point chunk_opened{};
  bool broken = false;
  while (true) {
    Slot* s = queue_.pop(std::chrono::milliseconds(20));
    if (s == nullptr && stop_.load()) break;
    if (s != nullptr) {
      if (!broken) {
        try {
          if (!writer_.chunk_open()) chunk_opened = clock::now();
          writer_.write(s->channel, s->sequence, s->log_time, s->publish_time, s->data.data(),
                        s->size);
          written_.fetch_add(1, std::memory_order_relaxed);
        } catch (const McapError& e) {
          std::lock_guard lock(error_mutex_);
          error_ = e.what();
          broken = true;
        }
      }
      if (broken) failed_.fetch_add(1, std::memory_order_relaxed);
      queue_.release(s);
    }
    if (!broken && writer_.chunk_open() && clock::now() - chunk_opened > max_chunk_age_) {
      try {
        writer_.flush_chunk();
      } catch (const McapError& e) {
        std::lock_guard lock(error_mutex_);
        error_ = e.what();
        broken = true;
      }
    }
  }
}

}  // namespace tweezers::record
