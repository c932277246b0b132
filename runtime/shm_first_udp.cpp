#include "runtime/shm_first_udp.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/common/LocatorSelector.hpp>

#include <vector>

namespace tweezers::runtime {

namespace rtps = eprosima::fastdds::rtps;
namespace frtps = eprosima::fastrtps::rtps;

rtps::TransportInterface* ShmFirstUdpTransportDescriptor::create_transport() const {
  return new ShmFirstUdpTransport(*this);
}

ShmFirstUdpTransport::ShmFirstUdpTransport(const ShmFirstUdpTransportDescriptor& d)
    : ChainingTransport(d), descriptor_(d) {}

void ShmFirstUdpTransport::select_locators(frtps::LocatorSelector& selector) const {
  // The low-level transport starts its pass over every enabled entry, so the entries
  // already served by shared memory are disabled for the pass and enabled again after.
  auto& entries = selector.transport_starts();
  std::vector<frtps::LocatorSelectorEntry*> served;
  for (frtps::LocatorSelectorEntry* e : entries) {
    // Discovery and liveliness keep both paths: a peer SIGKILLed while holding a lock of
    // a participant's shared-memory port leaves that port unusable until its owner goes
    // (runtime/shared_memory.hpp), and a restarted peer must still discover the owner.
    if (e->enabled && !e->state.unicast.empty() && !e->remote_guid.is_builtin()) {
      e->enabled = false;
      served.push_back(e);
    }
  }
  low_level_transport_->select_locators(selector);
  for (frtps::LocatorSelectorEntry* e : served) e->enabled = true;
}

bool ShmFirstUdpTransport::send(frtps::SenderResource* low_sender_resource,
                                const frtps::octet* send_buffer, uint32_t send_buffer_size,
                                frtps::LocatorsIterator* destination_locators_begin,
                                frtps::LocatorsIterator* destination_locators_end,
                                const std::chrono::steady_clock::time_point& timeout) {
  return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                   destination_locators_end, timeout);
}

void ShmFirstUdpTransport::receive(rtps::TransportReceiverInterface* next_receiver,
                                   const frtps::octet* receive_buffer, uint32_t receive_buffer_size,
                                   const frtps::Locator_t& local_locator,
                                   const frtps::Locator_t& remote_locator) {
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
}

int prefer_shared_memory_over_udp(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) return 0;
  int wrapped = 0;
  bool shm_before = false;
  for (auto& t : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(t)) {
      shm_before = true;
    } else if (shm_before && std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(t)) {
      t = std::make_shared<ShmFirstUdpTransportDescriptor>(t);
      ++wrapped;
    }
  }
  return wrapped;
}

}  // namespace tweezers::runtime
