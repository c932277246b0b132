#pragma once
// A typed DataWriter. write() copies the sample; for plain types loan() hands out a
// sample inside the writer's (data-sharing) pool, so a 1.31 MB frame is filled in place
// and published without a copy.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include <array>
#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "common/clock.hpp"
#include "runtime/health.hpp"
#include "runtime/listeners.hpp"

namespace tweezers::runtime {

template <class PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  Writer(eprosima::fastdds::dds::Publisher* publisher, eprosima::fastdds::dds::DataWriter* writer,
         std::unique_ptr<WriterHealthListener> listener, TopicHealth& health)
      : publisher_(publisher), writer_(writer), listener_(std::move(listener)), health_(&health) {}
  Writer(Writer&& other) noexcept { *this = std::move(other); }
  Writer& operator=(Writer&& other) noexcept {
    reset();
    publisher_ = other.publisher_;
    writer_ = other.writer_;
    listener_ = std::move(other.listener_);
    health_ = other.health_;
    other.writer_ = nullptr;
    return *this;
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() { reset(); }

  bool write(const Sample& sample) noexcept {
    // write() takes a non-const void*; it does not modify the sample.
    bool ok = false;
    try {
      ok = writer_->write(const_cast<Sample*>(&sample));
    } catch (...) {
      // The shared-memory transport throws when a reader's process died holding its
      // port's lock (boost::interprocess "mutex timeout"): that reader is lost, not the
      // writer's process (uncaught, a SIGKILLed servo would abort the bridge here).
      return false;
    }
    if (ok) counted_write();
    return ok;
  }

  // Borrows a sample from the writer's pool (plain types only); nullptr when the type
  // is not plain or the pool is exhausted. Pass it to publish_loan() or discard_loan().
  Sample* loan() noexcept {
    void* sample = nullptr;
    if (writer_->loan_sample(sample) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return nullptr;
    }
    return static_cast<Sample*>(sample);
  }
  bool publish_loan(Sample* sample) noexcept {
    bool ok = false;
    try {
      ok = writer_->write(sample);
    } catch (...) {
      // As in write(): a dead reader's port, not ours to die of.
    }
    if (ok) {
      counted_write();
      return true;
    }
    writer_->discard_loan(reinterpret_cast<void*&>(sample));
    return false;
  }
  void discard_loan(Sample* sample) noexcept {
    void* p = sample;
    writer_->discard_loan(p);
  }

  // Touches every sample of the loan pool once and gives it back, so that no frame in a
  // running cell page-faults a fresh pool slot's shared memory in (hundreds of pages per
  // frame, under the writer's real-time thread). Node::make_writer calls it for frame
  // writers; returns the samples touched (0: not a loaning writer).
  int prefault_loans() noexcept {
    std::array<void*, kMaxPrefault> held{};
    int n = 0;
    while (n < kMaxPrefault && writer_->loan_sample(held[static_cast<std::size_t>(n)]) ==
                                   eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      std::memset(held[static_cast<std::size_t>(n)], 0, sizeof(Sample));
      ++n;
    }
    for (int i = 0; i < n; ++i) writer_->discard_loan(held[static_cast<std::size_t>(i)]);
    return n;
  }

  // Tells the readers this writer is alive without publishing. A topic whose liveliness is
  // manual (vision/features, config/qos/tweezers.xml) is asserted by each write; a writer
  // with nothing to publish for a while calls this, or its readers report it lost. False
  // when Fast DDS refuses (the kind is automatic, or the writer is not enabled).
  bool assert_liveliness() noexcept {
    return writer_->assert_liveliness() == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  int matched() const noexcept { return health_->matched.load(); }
  // Waits until at least n readers matched; false on timeout.
  bool wait_for_matched(int n, std::chrono::milliseconds timeout) const {
    return wait_until_matched(*health_, n, timeout);
  }
  const TopicHealth& health() const noexcept { return *health_; }
  eprosima::fastdds::dds::DataWriter* native() noexcept { return writer_; }

 private:
  static constexpr int kMaxPrefault = 64;  // more than any pool's depth here
  // The writer's offered-deadline misses where no DDS timer counts them (sample_timers off):
  // the gaps between its writes, TopicHealth::count_gap.
  void counted_write() noexcept {
    health_->samples.fetch_add(1, std::memory_order_relaxed);
    if (health_->gap_deadline_ns > 0) health_->count_gap(gap_clock_ns());
  }
  void reset() noexcept {
    if (writer_ != nullptr) {
      writer_->set_listener(nullptr);
      publisher_->delete_datawriter(writer_);
      writer_ = nullptr;
    }
  }
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::unique_ptr<WriterHealthListener> listener_;
  TopicHealth* health_ = nullptr;
};

}  // namespace tweezers::runtime
