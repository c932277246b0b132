#pragma once
// A UDPv4 transport that leaves to the shared-memory transport the readers it reaches.
//
// Fast DDS 2.9.1 keeps a same-host reader's UDP locators beside its shared-memory ones,
// and each registered transport then selects its own kind of locator for every reader
// (NetworkFactory::select_locators): a sample to a reader that takes it by a transport
// (the monitor's, the trial runner's, the recorder's: no data-sharing) goes out twice,
// through a shared-memory port and by a loopback datagram, and the reader drops the
// second. Later Fast DDS keeps only the shared-memory locators of such a reader. This
// wrapper does the same at selection time: it runs after the shared-memory transport
// (registered before it), and skips every reader that transport already chose a locator
// for. A reader on another host, or one without shared memory (a `--shared-memory no`
// node), has no shared-memory locator selected and gets its datagrams as before; builtin
// endpoints (discovery, liveliness) get both, so a shared-memory port wedged by a killed
// peer does not cut its owner off from discovery.
//
// docs/design/cpu-cost.md has the measurement.
#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <memory>

namespace tweezers::runtime {

struct ShmFirstUdpTransportDescriptor final
    : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
  explicit ShmFirstUdpTransportDescriptor(
      std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> udp)
      : ChainingTransportDescriptor(std::move(udp)) {}
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;
};

class ShmFirstUdpTransport final : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  explicit ShmFirstUdpTransport(const ShmFirstUdpTransportDescriptor& d);

  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override {
    return &descriptor_;
  }
  void select_locators(eprosima::fastrtps::rtps::LocatorSelector& selector) const override;
  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* send_buffer, uint32_t send_buffer_size,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;
  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* receive_buffer, uint32_t receive_buffer_size,
               const eprosima::fastrtps::rtps::Locator_t& local_locator,
               const eprosima::fastrtps::rtps::Locator_t& remote_locator) override;

 private:
  ShmFirstUdpTransportDescriptor descriptor_;
};

// Wraps the participant's UDPv4 user transports in ShmFirstUdpTransport when a
// shared-memory user transport comes before them (the project's profile); otherwise
// (builtin transports, UDP only, UDP listed first) leaves the transports as they are.
// Returns how many it wrapped.
int prefer_shared_memory_over_udp(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace tweezers::runtime
