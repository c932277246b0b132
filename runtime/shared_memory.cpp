#include "runtime/shared_memory.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <memory>

namespace tweezers::runtime {

void drop_shared_memory_transport(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  auto& transports = qos.transport().user_transports;
  transports.erase(
      std::remove_if(transports.begin(), transports.end(),
                     [](const auto& t) {
                       return std::dynamic_pointer_cast<SharedMemTransportDescriptor>(t) != nullptr;
                     }),
      transports.end());
  if (transports.empty()) {
    transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  qos.transport().use_builtin_transports = false;
}

}  // namespace tweezers::runtime
