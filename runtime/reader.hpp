#pragma once
// A typed DataReader. take() copies; take_loaned() hands the callback samples that
// live in the middleware (zero copy for plain types by data-sharing). Both catch a
// payload that fails to deserialize (fastddsgen 2.3 code lets fastcdr throw out of
// take) and samples that break their IDL bounds, count them as malformed, and go on.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "runtime/health.hpp"
#include "runtime/listeners.hpp"
#include "runtime/polled_reader.hpp"
#include "runtime/validate.hpp"

namespace tweezers::runtime {

// Stops a Reader::on_data callback when destroyed or cleared. Move-only.
class DataCallback {
 public:
  DataCallback() = default;
  explicit DataCallback(std::function<void()> stop) : stop_(std::move(stop)) {}
  DataCallback(DataCallback&& other) noexcept : stop_(std::exchange(other.stop_, {})) {}
  DataCallback& operator=(DataCallback&& other) noexcept {
    clear();
    stop_ = std::exchange(other.stop_, {});
    return *this;
  }
  DataCallback(const DataCallback&) = delete;
  DataCallback& operator=(const DataCallback&) = delete;
  ~DataCallback() { clear(); }
  void clear() {
    if (stop_) std::exchange(stop_, {})();
  }

 private:
  std::function<void()> stop_;
};

template <class PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;
  static constexpr int kMaxSkipped = 64;

  Reader(eprosima::fastdds::dds::Subscriber* subscriber, eprosima::fastdds::dds::DataReader* reader,
         std::unique_ptr<ReaderHealthListener> listener, TopicHealth& health)
      : subscriber_(subscriber),
        reader_(reader),
        listener_(std::move(listener)),
        health_(&health),
        waitset_(std::make_unique<eprosima::fastdds::dds::WaitSet>()) {
    auto& condition = reader_->get_statuscondition();
    condition.set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
    waitset_->attach_condition(condition);
  }
  Reader(Reader&& other) noexcept { *this = std::move(other); }
  Reader& operator=(Reader&& other) noexcept {
    reset();
    subscriber_ = other.subscriber_;
    reader_ = other.reader_;
    listener_ = std::move(other.listener_);
    health_ = other.health_;
    waitset_ = std::move(other.waitset_);
    poll_cpu_ = other.poll_cpu_;
    other.reader_ = nullptr;
    return *this;
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() { reset(); }

  // Copies the oldest unread valid sample into out. False when there is none.
  bool take(Sample& out, eprosima::fastdds::dds::SampleInfo* info_out = nullptr) noexcept {
    eprosima::fastdds::dds::SampleInfo info;
    // Bounded: a payload that keeps failing must not spin the caller forever.
    for (int attempt = 0; attempt < kMaxSkipped; ++attempt) {
      eprosima::fastrtps::types::ReturnCode_t rc;
      try {
        rc = reader_->take_next_sample(&out, &info);
      } catch (const eprosima::fastcdr::exception::Exception&) {
        health_->malformed.fetch_add(1, std::memory_order_relaxed);
        continue;
      } catch (const std::exception&) {
        health_->malformed.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return false;
      if (!info.valid_data) continue;
      if (!within_bounds(out)) {
        health_->malformed.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      health_->samples.fetch_add(1, std::memory_order_relaxed);
      count_gap(info);
      if (info_out != nullptr) *info_out = info;
      return true;
    }
    return false;
  }

  // Takes up to max_samples loaned samples and calls fn(const Sample&, const SampleInfo&)
  // on each valid one; the loan is returned afterwards. Returns how many fn saw.
  template <class Fn>
  int take_loaned(Fn&& fn, int max_samples = 1) noexcept {
    eprosima::fastdds::dds::LoanableSequence<Sample> data;
    eprosima::fastdds::dds::SampleInfoSeq infos;
    eprosima::fastrtps::types::ReturnCode_t rc;
    try {
      rc = reader_->take(data, infos, max_samples);
    } catch (const std::exception&) {
      health_->malformed.fetch_add(1, std::memory_order_relaxed);
      return 0;
    }
    if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return 0;
    int seen = 0;
    for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      if (!infos[i].valid_data) continue;
      if (!within_bounds(data[i])) {
        health_->malformed.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      health_->samples.fetch_add(1, std::memory_order_relaxed);
      count_gap(infos[i]);
      ++seen;
      fn(static_cast<const Sample&>(data[i]),
         static_cast<const eprosima::fastdds::dds::SampleInfo&>(infos[i]));
    }
    reader_->return_loan(data, infos);
    return seen;
  }

  // Takes everything queued and keeps the newest valid sample in out. False if none.
  bool take_latest(Sample& out) noexcept {
    bool any = false;
    while (take(out)) any = true;
    return any;
  }

  // Blocks until a sample is available or the timeout passes. True if data is there.
  bool wait(std::chrono::nanoseconds timeout) noexcept {
    if (reader_->get_unread_count() > 0) return true;
    eprosima::fastdds::dds::ConditionSeq active;
    const auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(secs.count()),
                                           static_cast<uint32_t>((timeout - secs).count()));
    waitset_->wait(active, d);
    return reader_->get_unread_count() > 0;
  }

  // Calls fn in Fast DDS's delivery thread (data-sharing listener or transport receive
  // thread) whenever samples arrive, instead of a node thread waking at wait(): one
  // context switch fewer per sample, which is most of a hop's cost on a small machine.
  // fn takes the samples itself (take_loaned, take) and must not block.
  //
  // Lock order: Fast DDS holds this reader's mutex while it calls fn, so fn may take a
  // node's state mutex inside, but no thread may call into this reader while holding
  // that state mutex. fn therefore takes its samples before locking state (take_loaned
  // calls its per-sample function outside the reader's mutex when run from a node
  // thread). Samples already queued when fn is set raise no call of their own, so fn
  // runs once here, in the caller's thread, for them.
  //
  // The calls stop when the returned DataCallback is destroyed or cleared, which waits
  // for a call in progress: declare it after the state fn uses, so it goes first. It
  // holds the DDS reader and its listener, not this object, so the Reader may move, but
  // it must not outlive the Reader.
  //
  // A polled reader (poll_on_cpu, from --poll-reader) calls fn from a thread spinning on
  // its CPU instead (polled_reader.hpp); the listener then never delivers data_available.
  [[nodiscard]] DataCallback on_data(std::function<void()> fn) {
    if (poll_cpu_ >= 0) {
      auto polled = std::make_shared<PolledDelivery>(*reader_, poll_cpu_, std::move(fn));
      if (!polled->setup_error().empty()) {
        throw std::runtime_error("polled reader on '" +
                                 reader_->get_topicdescription()->get_name() +
                                 "': " + polled->setup_error());
      }
      return DataCallback([polled]() mutable { polled.reset(); });
    }
    std::function<void()> first = fn;
    set_callback(*listener_, *reader_, std::move(fn));
    if (reader_->get_unread_count() > 0) first();
    return DataCallback(
        [listener = listener_.get(), reader = reader_] { set_callback(*listener, *reader, {}); });
  }

  // Makes on_data spin on cpu instead of using the listener (Node::make_reader does this
  // for the topics of NodeOptions::poll_readers). Before on_data; -1 turns it off.
  void poll_on_cpu(int cpu) noexcept { poll_cpu_ = cpu; }
  int poll_cpu() const noexcept { return poll_cpu_; }

  int matched() const noexcept { return health_->matched.load(); }
  bool wait_for_matched(int n, std::chrono::milliseconds timeout) const {
    return wait_until_matched(*health_, n, timeout);
  }
  const TopicHealth& health() const noexcept { return *health_; }
  eprosima::fastdds::dds::DataReader* native() noexcept { return reader_; }

 private:
  static void set_callback(ReaderHealthListener& listener,
                           eprosima::fastdds::dds::DataReader& reader, std::function<void()> fn) {
    const bool set = static_cast<bool>(fn);
    listener.set_on_data(std::move(fn));
    auto mask = eprosima::fastdds::dds::StatusMask::all();
    if (!set) mask = mask >> eprosima::fastdds::dds::StatusMask::data_available();
    reader.set_listener(&listener, mask);
  }
  void count_gap(const eprosima::fastdds::dds::SampleInfo& info) noexcept {
    health_->count_gap(info.reception_timestamp.to_ns());
  }
  void reset() noexcept {
    if (reader_ != nullptr) {
      if (waitset_) waitset_->detach_condition(reader_->get_statuscondition());
      reader_->set_listener(nullptr);
      listener_->set_on_data({});
      subscriber_->delete_datareader(reader_);
      reader_ = nullptr;
    }
  }
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::unique_ptr<ReaderHealthListener> listener_;
  TopicHealth* health_ = nullptr;
  std::unique_ptr<eprosima::fastdds::dds::WaitSet> waitset_;
  int poll_cpu_ = -1;
};

}  // namespace tweezers::runtime
