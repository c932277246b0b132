#include "runtime/listeners.hpp"

namespace tweezers::runtime {

using namespace eprosima::fastdds::dds;

void WriterHealthListener::on_publication_matched(DataWriter*, const PublicationMatchedStatus& s) {
  health_.matched.store(s.current_count);
}

void WriterHealthListener::on_offered_deadline_missed(DataWriter*,
                                                      const OfferedDeadlineMissedStatus& s) {
  health_.deadline_missed.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
}

void WriterHealthListener::on_liveliness_lost(DataWriter*, const LivelinessLostStatus& s) {
  health_.liveliness_lost.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
}

void WriterHealthListener::on_offered_incompatible_qos(DataWriter*,
                                                       const OfferedIncompatibleQosStatus& s) {
  health_.incompatible_qos.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
  log_.warn(
      "writer on '%s' refused a reader with incompatible QoS (policy id %u); "
      "a deadline must be set on both sides from the same rate",
      health_.topic.c_str(), s.last_policy_id);
}

void ReaderHealthListener::on_subscription_matched(DataReader*,
                                                   const SubscriptionMatchedStatus& s) {
  health_.matched.store(s.current_count);
}

void ReaderHealthListener::on_requested_deadline_missed(DataReader*,
                                                        const RequestedDeadlineMissedStatus& s) {
  health_.deadline_missed.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
}

void ReaderHealthListener::on_liveliness_changed(DataReader*, const LivelinessChangedStatus& s) {
  health_.liveliness_changes.fetch_add(1);
  if (s.not_alive_count_change > 0) {
    health_.liveliness_lost.fetch_add(static_cast<std::uint64_t>(s.not_alive_count_change));
  }
  health_.alive_writers.store(s.alive_count);
}

void ReaderHealthListener::on_sample_lost(DataReader*, const SampleLostStatus& s) {
  health_.samples_lost.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
}

}  // namespace tweezers::runtime

namespace tweezers::runtime {

void ReaderHealthListener::on_requested_incompatible_qos(DataReader*,
                                                         const RequestedIncompatibleQosStatus& s) {
  health_.incompatible_qos.fetch_add(static_cast<std::uint64_t>(s.total_count_change));
  log_.warn(
      "reader on '%s' refused a writer with incompatible QoS (policy id %u); "
      "a deadline must be set on both sides from the same rate",
      health_.topic.c_str(), s.last_policy_id);
}

void ReaderHealthListener::on_data_available(DataReader*) {
  std::lock_guard lock(on_data_mutex_);
  if (on_data_) on_data_();
}

void ReaderHealthListener::set_on_data(std::function<void()> fn) {
  std::lock_guard lock(on_data_mutex_);
  on_data_ = std::move(fn);
}

}  // namespace tweezers::runtime
