#pragma once
// DDS listeners that count deadline misses, liveliness changes and lost samples per
// topic. They sit on each DataWriter and DataReader (a participant-level deadline
// listener can crash in Fast DDS 2.9).
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <functional>
#include <mutex>

#include "common/log.hpp"
#include "runtime/health.hpp"

namespace tweezers::runtime {

class WriterHealthListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterHealthListener(TopicHealth& health, common::Logger& log) : health_(health), log_(log) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;

 private:
  TopicHealth& health_;
  common::Logger& log_;
};

class ReaderHealthListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderHealthListener(TopicHealth& health, common::Logger& log) : health_(health), log_(log) {}
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  // Runs fn in the thread that delivered the sample (Reader::on_data).
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void set_on_data(std::function<void()> fn);

 private:
  TopicHealth& health_;
  common::Logger& log_;
  // Held while fn runs, so clearing it waits for a call in progress.
  std::mutex on_data_mutex_;
  std::function<void()> on_data_;
};

}  // namespace tweezers::runtime
