#pragma once
// Counts the heap allocations of a test binary, as Drake's LimitMalloc does, so a test can
// hold a hot path to "allocates nothing after start-up". Link tweezers::test_alloc_counter
// into the test binary: it replaces malloc, calloc, realloc and the aligned allocators for
// the whole binary (operator new and Eigen both allocate through them), so link it only
// into the binaries that count.
namespace tweezers::test {

// Allocations made so far by every thread of this process.
long allocation_count() noexcept;

// Allocations since construction (or the last restart()).
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(allocation_count()) {}
  long count() const noexcept { return allocation_count() - start_; }
  void restart() noexcept { start_ = allocation_count(); }

 private:
  long start_;
};

}  // namespace tweezers::test
