// --shared-memory no (NodeOptions::shared_memory = false): the participant keeps no SHM
// transport, every writer and reader has data-sharing off, and the node still exchanges
// samples with a node that has both (by UDP); the option's default is the node's own.
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <chrono>
#include <vector>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

int shm_transports(rt::Node& node) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  node.participant()->get_qos(qos);
  int n = qos.transport().use_builtin_transports ? 1 : 0;  // the built-ins include SHM
  for (const auto& t : qos.transport().user_transports) {
    n += std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) !=
         nullptr;
  }
  return n;
}

}  // namespace

TEST(SharedMemoryOff, NoShmTransportNoDataSharingAndStillTalksToASharedMemoryNode) {
  tweezers::common::Logger log("shm-off-test");
  const int domain = tweezers::test::test_domain();
  const std::string qos = tweezers::test::source_path("config/qos/tweezers.xml");
  rt::Node isolated(
      {.name = "isolated", .domain_id = domain, .qos_file = qos, .shared_memory = false}, log);
  rt::Node shared({.name = "shared", .domain_id = domain, .qos_file = qos}, log);
  EXPECT_EQ(shm_transports(isolated), 0);
  EXPECT_GT(shm_transports(shared), 0);

  auto writer =
      isolated.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState);
  auto reader = isolated.make_reader<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                   rt::Role::kCommand);
  // Asked for by name too: the node's rule wins over an entity's override.
  auto forced = isolated.make_reader<msgs::EStopPubSubType>(rt::topics::kEStop, rt::Role::kEvents,
                                                            {.data_sharing = true});
  using eprosima::fastdds::dds::OFF;
  EXPECT_EQ(writer.native()->get_qos().data_sharing().kind(), OFF);
  EXPECT_EQ(reader.native()->get_qos().data_sharing().kind(), OFF);
  EXPECT_EQ(forced.native()->get_qos().data_sharing().kind(), OFF);

  auto peer_reader =
      shared.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState);
  EXPECT_NE(peer_reader.native()->get_qos().data_sharing().kind(), OFF);
  ASSERT_TRUE(writer.wait_for_matched(1, 10s));
  ASSERT_TRUE(peer_reader.wait_for_matched(1, 10s));
  msgs::JointState out;
  out.seq(7);
  msgs::JointState in;
  bool got = false;
  for (int i = 0; i < 200 && !got; ++i) {
    writer.write(out);
    got = peer_reader.wait(10ms) && peer_reader.take(in);
  }
  ASSERT_TRUE(got) << "no joint state crossed from the isolated node";
  EXPECT_EQ(in.seq(), 7U);
}

TEST(SharedMemoryOff, OptionParsesWithTheNodesDefault) {
  auto parse = [](bool node_default, std::vector<const char*> argv) {
    tweezers::common::Cli cli("t", "t");
    rt::add_node_options(cli, "t", "", node_default);
    cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
    return rt::node_options(cli).shared_memory;
  };
  EXPECT_TRUE(parse(true, {"t"}));
  EXPECT_FALSE(parse(false, {"t"}));
  EXPECT_TRUE(parse(false, {"t", "--shared-memory", "yes"}));
  EXPECT_FALSE(parse(true, {"t", "--shared-memory", "no"}));
  EXPECT_THROW(parse(true, {"t", "--shared-memory", "maybe"}), tweezers::common::CliError);
}
