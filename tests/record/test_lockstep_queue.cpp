// The order lockstep replay publishes in: a frame after the joint states stamped up to
// its exposure, even when the file has them after it.
#include <gtest/gtest.h>

#include "services/record/lockstep_queue.hpp"

namespace rec = tweezers::record;
using rec::TopicKind;

namespace {

rec::Pending msg(TopicKind k, std::uint64_t stamp) {
  rec::Pending p;
  p.kind = k;
  p.stamp_ns = stamp;
  return p;
}

std::vector<std::pair<TopicKind, std::uint64_t>> drain(rec::LockstepQueue& q) {
  std::vector<std::pair<TopicKind, std::uint64_t>> out;
  while (auto p = q.pop()) out.emplace_back(p->kind, p->stamp_ns);
  return out;
}

}  // namespace

TEST(LockstepQueue, JointStateRecordedAfterItsFrameGoesFirst) {
  rec::LockstepQueue q;
  q.push(msg(TopicKind::kFrame, 100));
  EXPECT_TRUE(drain(q).empty()) << "a frame waits for its joint state";
  q.push(msg(TopicKind::kJointState, 100));
  q.push(msg(TopicKind::kJointState, 200));
  q.finish();
  const auto out = drain(q);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], std::make_pair(TopicKind::kJointState, std::uint64_t{100}));
  EXPECT_EQ(out[1], std::make_pair(TopicKind::kFrame, std::uint64_t{100}));
  EXPECT_EQ(out[2], std::make_pair(TopicKind::kJointState, std::uint64_t{200}));
}

TEST(LockstepQueue, NextJointStateReadBeforeItsFrameWaitsForTheFrame) {
  rec::LockstepQueue q;
  q.push(msg(TopicKind::kJointState, 100));
  q.push(msg(TopicKind::kJointState, 200));  // taken before frame 100 by the recorder
  q.push(msg(TopicKind::kFrame, 100));
  q.push(msg(TopicKind::kFrame, 200));
  q.finish();
  const auto out = drain(q);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], std::make_pair(TopicKind::kJointState, std::uint64_t{100}));
  EXPECT_EQ(out[1], std::make_pair(TopicKind::kFrame, std::uint64_t{100}));
  EXPECT_EQ(out[2], std::make_pair(TopicKind::kJointState, std::uint64_t{200}));
  EXPECT_EQ(out[3], std::make_pair(TopicKind::kFrame, std::uint64_t{200}));
}

TEST(LockstepQueue, FileOrderKeptWhenAlreadyRight) {
  rec::LockstepQueue q;
  q.push(msg(TopicKind::kTrial, 0));
  q.push(msg(TopicKind::kJointState, 100));
  q.push(msg(TopicKind::kFrame, 100));
  q.push(msg(TopicKind::kJointState, 200));
  q.push(msg(TopicKind::kFrame, 200));
  q.finish();
  const auto out = drain(q);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].first, TopicKind::kTrial);
  EXPECT_EQ(out[2], std::make_pair(TopicKind::kFrame, std::uint64_t{100}));
  EXPECT_EQ(out[4], std::make_pair(TopicKind::kFrame, std::uint64_t{200}));
}

TEST(LockstepQueue, LastFrameGoesAtTheEndOfTheFile) {
  rec::LockstepQueue q;
  q.push(msg(TopicKind::kFrame, 100));
  EXPECT_FALSE(q.pop());
  q.finish();
  EXPECT_TRUE(q.pop());
  EXPECT_TRUE(q.empty());
}

TEST(LockstepQueue, FrameWithoutJointStatesGoesOnceTheWindowFills) {
  rec::LockstepQueue q(4);
  q.push(msg(TopicKind::kFrame, 100));
  for (int i = 0; i < 4; ++i) q.push(msg(TopicKind::kTrial, 0));
  const auto p = q.pop();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, TopicKind::kFrame);
}

TEST(LockstepQueue, StampsReadAtTheirCdrOffsets) {
  std::vector<std::uint8_t> frame(4 + 64, 0);
  frame[4] = 7;         // frame_seq
  frame[4 + 8] = 0x2A;  // exposure_ns
  EXPECT_EQ(rec::frame_seq_of(frame.data(), frame.size()), 7u);
  EXPECT_EQ(rec::frame_exposure_of(frame.data(), frame.size()), 0x2Au);
  EXPECT_EQ(rec::frame_seq_of(frame.data(), 6), 0u) << "too short: 0, not a read past the end";
}
