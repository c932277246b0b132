// The order lockstep replay publishes joint states in: by stamp, each before the frames
// stamped at or after it, however far from them the file holds it.
#include <gtest/gtest.h>

#include "services/record/lockstep_queue.hpp"

namespace rec = tweezers::record;

namespace {

std::vector<std::uint64_t> until(rec::JointStateFeed& f, std::uint64_t stamp) {
  std::vector<std::uint64_t> out;
  f.take_until(stamp, [&](const rec::Pending& p) { out.push_back(p.stamp_ns); });
  return out;
}

}  // namespace

TEST(JointStateFeed, GivesJointStatesUpToEachFrameInStampOrder) {
  rec::JointStateFeed f;
  const std::uint8_t b = 0;
  for (std::uint64_t s : {300u, 100u, 200u, 400u}) f.add(s, &b, 1);  // file order shuffled
  f.seal();
  EXPECT_EQ(until(f, 50), std::vector<std::uint64_t>{});
  EXPECT_EQ(until(f, 100), std::vector<std::uint64_t>{100});
  EXPECT_EQ(until(f, 100), std::vector<std::uint64_t>{}) << "each is given once";
  EXPECT_EQ(until(f, 350), (std::vector<std::uint64_t>{200, 300}));
  std::vector<std::uint64_t> rest;
  f.take_rest([&](const rec::Pending& p) { rest.push_back(p.stamp_ns); });
  EXPECT_EQ(rest, std::vector<std::uint64_t>{400});
}

TEST(JointStateFeed, EqualStampsKeepTheFileOrder) {
  rec::JointStateFeed f;
  const std::uint8_t first = 1, second = 2;
  f.add(100, &first, 1);
  f.add(100, &second, 1);
  f.seal();
  std::vector<std::uint8_t> order;
  f.take_until(100, [&](const rec::Pending& p) { order.push_back(p.data[0]); });
  EXPECT_EQ(order, (std::vector<std::uint8_t>{1, 2}));
}

TEST(JointStateFeed, StampsReadAtTheirCdrOffsets) {
  std::vector<std::uint8_t> frame(4 + 64, 0);
  frame[4] = 7;         // frame_seq
  frame[4 + 8] = 0x2A;  // exposure_ns
  EXPECT_EQ(rec::frame_seq_of(frame.data(), frame.size()), 7u);
  EXPECT_EQ(rec::frame_exposure_of(frame.data(), frame.size()), 0x2Au);
  EXPECT_EQ(rec::frame_seq_of(frame.data(), 6), 0u) << "too short: 0, not a read past the end";
  std::vector<std::uint8_t> js(4 + 72, 0);
  js[4 + 56] = 0x11;  // stamp_ns, after last_applied (a Trace) and seq
  EXPECT_EQ(rec::joint_state_stamp_of(js.data(), js.size()), 0x11u);
}
