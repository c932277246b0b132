// The recorder's lock-free queue under contention: several takers acquire, fill and
// commit slots while one writer pops and releases them. Every committed slot is popped
// exactly once, in each taker's own order, what found no free slot is counted as a drop
// (never lost silently), and a sleeping writer wakes for a commit and for wake().
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "services/record/record_queue.hpp"

namespace rec = tweezers::record;
using namespace std::chrono_literals;

TEST(RecordQueue, EveryCommitIsPoppedOnceAndEveryMissCounted) {
  constexpr int kTakers = 3;
  constexpr std::uint32_t kEach = 20000;
  rec::RecordQueue q(8, 64, 8, 16);
  std::atomic<int> done{0};
  std::vector<std::uint64_t> committed(kTakers, 0), missed(kTakers, 0);
  std::vector<std::thread> takers;
  for (int t = 0; t < kTakers; ++t) {
    takers.emplace_back([&, t] {
      for (std::uint32_t i = 0; i < kEach; ++i) {
        const bool large = i % 2 == 0;
        rec::Slot* s = q.acquire(large);
        if (s == nullptr) {
          ++missed[static_cast<std::size_t>(t)];
          continue;
        }
        s->channel = static_cast<std::uint16_t>(t);
        s->sequence = i;
        std::memcpy(s->data.data(), &i, sizeof i);
        s->size = sizeof i;
        q.commit(s);
        ++committed[static_cast<std::size_t>(t)];
      }
      done.fetch_add(1);
    });
  }
  std::vector<std::int64_t> last(kTakers, -1);
  std::uint64_t popped = 0;
  int out_of_order = 0, wrong_payload = 0;
  while (true) {
    rec::Slot* s = q.pop(5ms);
    if (s == nullptr) {
      if (done.load() == kTakers) {
        s = q.pop(5ms);  // a commit finishing just now
        if (s == nullptr) break;
      } else {
        continue;
      }
    }
    std::uint32_t v = 0;
    std::memcpy(&v, s->data.data(), sizeof v);
    if (v != s->sequence) ++wrong_payload;
    if (static_cast<std::int64_t>(s->sequence) <= last[s->channel]) ++out_of_order;
    last[s->channel] = s->sequence;
    ++popped;
    q.release(s);
  }
  for (auto& t : takers) t.join();
  std::uint64_t all_committed = 0, all_missed = 0;
  for (int t = 0; t < kTakers; ++t) {
    all_committed += committed[static_cast<std::size_t>(t)];
    all_missed += missed[static_cast<std::size_t>(t)];
  }
  EXPECT_EQ(popped, all_committed);
  EXPECT_EQ(all_committed + all_missed, static_cast<std::uint64_t>(kTakers) * kEach);
  const rec::QueueStats st = q.stats();
  EXPECT_EQ(st.committed, all_committed);
  EXPECT_EQ(st.dropped_large + st.dropped_small, all_missed);
  EXPECT_LE(st.max_in_use_large, 8u);
  EXPECT_LE(st.max_in_use_small, 8u);
  EXPECT_EQ(q.in_use(true), 0u);
  EXPECT_EQ(q.in_use(false), 0u);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(wrong_payload, 0);
}

TEST(RecordQueue, ASleepingWriterWakesForACommitAndForWake) {
  rec::RecordQueue q(2, 8, 2, 8);
  std::thread later([&] {
    std::this_thread::sleep_for(50ms);
    q.commit(q.acquire(false));
  });
  const auto t0 = std::chrono::steady_clock::now();
  rec::Slot* s = q.pop(5000ms);
  const auto waited = std::chrono::steady_clock::now() - t0;
  later.join();
  ASSERT_NE(s, nullptr);
  EXPECT_LT(waited, 2000ms) << "the commit did not wake the writer";
  q.release(s);
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    q.wake();
  });
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(q.pop(5000ms), nullptr);
  EXPECT_LT(std::chrono::steady_clock::now() - t1, 2000ms) << "wake() did not end the wait";
  waker.join();
}
