// ShmFirstUdpTransport: a reader the shared-memory transport already chose a locator for
// gets no datagram as well; every other reader gets its UDP locators as the plain UDPv4
// transport gives them. The selector is Fast DDS's own, run the way NetworkFactory runs it
// (selection_start, then each registered transport in order), with the shared-memory pass
// done by hand so that no shared-memory segment is needed.
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/rtps/common/LocatorSelector.hpp>

#include <memory>

#include "runtime/shm_first_udp.hpp"

namespace rt = tweezers::runtime;
namespace rtps = eprosima::fastdds::rtps;
namespace frtps = eprosima::fastrtps::rtps;

namespace {

frtps::Locator_t udp_locator(std::uint32_t port) {
  frtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  frtps::IPLocator::setIPv4(l, 127, 0, 0, 1);
  l.port = port;
  return l;
}

frtps::Locator_t shm_locator(std::uint32_t port) {
  frtps::Locator_t l;
  l.kind = LOCATOR_KIND_SHM;
  l.port = port;
  return l;
}

struct TwoReaders {
  // on_host: SHM and UDP locators (a same-host reader without data-sharing);
  // remote: UDP only (another host, or a --shared-memory no node).
  frtps::LocatorSelectorEntry on_host{4, 1};
  frtps::LocatorSelectorEntry remote{4, 1};
  frtps::LocatorSelector selector{eprosima::fastrtps::ResourceLimitedContainerConfig{}};
  TwoReaders() {
    on_host.remote_guid.guidPrefix.value[0] = 1;
    on_host.remote_guid.entityId.value[3] = 4;
    remote.remote_guid.guidPrefix.value[0] = 2;
    remote.remote_guid.entityId.value[3] = 4;
    on_host.unicast.push_back(shm_locator(7413));
    on_host.unicast.push_back(udp_locator(7413));
    remote.unicast.push_back(udp_locator(7415));
    selector.add_entry(&on_host);
    selector.add_entry(&remote);
    selector.reset(true);
    selector.selection_start();
    // The shared-memory transport's pass (registered first): the SHM locator, index 0.
    selector.transport_starts();
    on_host.state.unicast.push_back(0);
    selector.select(0);
  }
};

std::unique_ptr<rtps::TransportInterface> init(rtps::TransportDescriptorInterface& d) {
  std::unique_ptr<rtps::TransportInterface> t(d.create_transport());
  EXPECT_TRUE(t->init());
  return t;
}

}  // namespace

TEST(ShmFirstUdp, PlainUdpAlsoSelectsTheReaderSharedMemoryReaches) {
  // What the wrapper is for: Fast DDS 2.9.1's UDPv4 transport sends to that reader too.
  rtps::UDPv4TransportDescriptor d;
  auto udp = init(d);
  TwoReaders r;
  udp->select_locators(r.selector);
  EXPECT_EQ(r.on_host.state.unicast.size(), 2u) << "the SHM locator and the UDP one";
  EXPECT_EQ(r.remote.state.unicast.size(), 1u);
}

TEST(ShmFirstUdp, LeavesTheReaderSharedMemoryReachesAndServesTheRest) {
  rt::ShmFirstUdpTransportDescriptor d(std::make_shared<rtps::UDPv4TransportDescriptor>());
  auto udp = init(d);
  TwoReaders r;
  udp->select_locators(r.selector);
  ASSERT_EQ(r.on_host.state.unicast.size(), 1u) << "no datagram beside the shared memory";
  EXPECT_EQ(r.on_host.state.unicast[0], 0u);
  ASSERT_EQ(r.remote.state.unicast.size(), 1u) << "the UDP-only reader keeps its datagrams";
  EXPECT_EQ(r.remote.state.unicast[0], 0u);
  EXPECT_TRUE(r.on_host.enabled) << "the entry is enabled again after the pass";
  EXPECT_TRUE(r.remote.enabled);
  EXPECT_EQ(r.selector.selected_size(), 2u);
}

TEST(ShmFirstUdp, DiscoveryKeepsItsDatagramsBesideSharedMemory) {
  rt::ShmFirstUdpTransportDescriptor d(std::make_shared<rtps::UDPv4TransportDescriptor>());
  auto udp = init(d);
  TwoReaders r;
  r.on_host.remote_guid.entityId = frtps::c_EntityId_SEDPPubReader;  // a builtin reader
  ASSERT_TRUE(r.on_host.remote_guid.is_builtin());
  udp->select_locators(r.selector);
  EXPECT_EQ(r.on_host.state.unicast.size(), 2u) << "a builtin reader keeps both paths";
}

TEST(ShmFirstUdp, WrapsOnlyUdpThatComesAfterSharedMemory) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  auto& t = qos.transport().user_transports;
  t.push_back(std::make_shared<rtps::UDPv4TransportDescriptor>());
  t.push_back(std::make_shared<rtps::SharedMemTransportDescriptor>());
  t.push_back(std::make_shared<rtps::UDPv4TransportDescriptor>());
  EXPECT_EQ(rt::prefer_shared_memory_over_udp(qos), 1);
  EXPECT_NE(std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(t[0]), nullptr)
      << "UDP before shared memory runs before it: nothing to leave out";
  EXPECT_NE(std::dynamic_pointer_cast<rt::ShmFirstUdpTransportDescriptor>(t[2]), nullptr);
  EXPECT_EQ(rt::prefer_shared_memory_over_udp(qos), 0)
      << "a wrapped transport is not wrapped again";

  eprosima::fastdds::dds::DomainParticipantQos builtin;  // builtin transports: untouched
  EXPECT_EQ(rt::prefer_shared_memory_over_udp(builtin), 0);
}
