#pragma once
// Logs what a node's participant learns of the others: each remote participant
// discovered or gone, and with DDS Security whether it passed authentication. A secured
// link that never matches shows here as a participant discovered and never authenticated
// (or refused), which Fast DDS 2.9 otherwise does not say.
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <atomic>
#include <cstdint>

#include "common/log.hpp"

namespace tweezers::runtime {

class ParticipantLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit ParticipantLog(common::Logger& log) : log_(log) {}

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  std::uint64_t refused() const noexcept { return refused_.load(); }

 private:
  common::Logger& log_;
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace tweezers::runtime
