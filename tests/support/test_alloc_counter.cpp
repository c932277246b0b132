// The allocation counter sees what the no-allocation tests are meant to catch (operator
// new, malloc, the aligned allocators), or their zero proves nothing; and counts nothing
// when nothing allocates.
#include "tests/support/alloc_counter.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace tweezers::test {
namespace {

// The compiler may drop an allocation whose memory nothing uses (GCC does, for calloc,
// aligned_alloc and new/delete pairs): this makes each one used.
void escape(void* p) {
  asm volatile("" : : "g"(p) : "memory");
}

TEST(AllocationCounter, SeesOperatorNewAndMalloc) {
  AllocationCounter counter;
  auto p = std::make_unique<int>(3);
  escape(p.get());
  EXPECT_EQ(counter.count(), 1);
  counter.restart();
  void* m = std::malloc(64);
  void* c = std::calloc(4, 16);
  m = std::realloc(m, 4096);
  escape(m);
  escape(c);
  EXPECT_EQ(counter.count(), 3);
  std::free(m);
  std::free(c);
  EXPECT_EQ(*p, 3);
}

TEST(AllocationCounter, SeesAlignedAllocations) {
  struct alignas(128) Wide {
    double v[16];
  };
  AllocationCounter counter;
  auto w = std::make_unique<Wide>();
  void* a = std::aligned_alloc(64, 256);
  void* b = nullptr;
  ASSERT_EQ(posix_memalign(&b, 64, 256), 0);
  escape(w.get());
  escape(a);
  escape(b);
  EXPECT_EQ(counter.count(), 3);
  std::free(a);
  std::free(b);
  w->v[0] = 1.0;
  EXPECT_EQ(w->v[0], 1.0);
}

TEST(AllocationCounter, CountsNothingWhenNothingAllocates) {
  std::vector<double> v(1000, 1.0);
  const AllocationCounter counter;
  double sum = 0.0;
  for (double x : v) sum += x;
  v.assign(500, 2.0);  // within capacity
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(sum, 1000.0);
}

TEST(AllocationCounter, SeesOtherThreadsOfTheProcess) {
  std::atomic<bool> go{false}, done{false};
  std::thread t([&] {
    while (!go.load()) std::this_thread::yield();
    auto p = std::make_unique<std::vector<int>>(100);
    escape(p.get());
    done.store(p->size() == 100);
  });
  const AllocationCounter counter;  // after the thread exists: only its allocations count
  go.store(true);
  t.join();
  EXPECT_TRUE(done.load());
  EXPECT_GE(counter.count(), 2);
}

}  // namespace
}  // namespace tweezers::test
