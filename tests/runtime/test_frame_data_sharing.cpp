// --frame-data-sharing off: a frame written from a loan reaches a reader of the same
// process in place (the writer's payload, not a copy of it); with data-sharing on, Fast
// DDS 2.9.1 copies it into the reader's pool. The sample's address tells them apart.
#include <gtest/gtest.h>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <chrono>
#include <cstring>
#include <thread>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

struct InProcess {
  const void* written = nullptr;
  const void* taken = nullptr;
  std::uint8_t first_byte = 0;
};

// One loaned frame from a writer node to a reader node of this process.
InProcess one_frame(bool frame_data_sharing, int domain) {
  tweezers::common::Logger log("frame-ds-test", tweezers::common::LogLevel::kWarn);
  rt::Node w({.name = "frames-w", .domain_id = domain, .frame_data_sharing = frame_data_sharing},
             log);
  rt::Node r({.name = "frames-r", .domain_id = domain}, log);
  auto out = w.make_writer<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames);
  auto in = r.make_reader<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames);
  EXPECT_EQ(out.native()->get_qos().data_sharing().kind(),
            frame_data_sharing ? eprosima::fastdds::dds::AUTO : eprosima::fastdds::dds::OFF);
  EXPECT_TRUE(out.wait_for_matched(1, 10s));
  EXPECT_TRUE(in.wait_for_matched(1, 10s));
  InProcess seen;
  msgs::Frame* f = out.loan();
  if (f == nullptr) {
    ADD_FAILURE() << "no loan";
    return seen;
  }
  f->data()[0] = 0x5a;
  seen.written = f;
  EXPECT_TRUE(out.publish_loan(f));
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (seen.taken == nullptr && std::chrono::steady_clock::now() < end) {
    in.take_loaned([&](const msgs::Frame& got, const eprosima::fastdds::dds::SampleInfo&) {
      seen.taken = &got;
      seen.first_byte = got.data()[0];
    });
    std::this_thread::sleep_for(1ms);
  }
  return seen;
}

}  // namespace

TEST(FrameDataSharing, OffHandsAReaderOfTheProcessTheWritersFrameInPlace) {
  const InProcess s = one_frame(false, tweezers::test::test_domain() + 7);
  ASSERT_NE(s.taken, nullptr) << "the frame did not arrive";
  EXPECT_EQ(s.first_byte, 0x5a);
  EXPECT_EQ(s.taken, s.written) << "copied, not shared";
}

TEST(FrameDataSharing, OnCopiesItIntoTheReadersPool) {
  const InProcess s = one_frame(true, tweezers::test::test_domain() + 8);
  ASSERT_NE(s.taken, nullptr) << "the frame did not arrive";
  EXPECT_EQ(s.first_byte, 0x5a);
  EXPECT_NE(s.taken, s.written) << "Fast DDS shares a data-sharing writer's frame in-process now";
}
