#include "services/record/lockstep_queue.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace tweezers::record {

namespace {

// The CDR body starts after the 4-byte encapsulation header; Trace is six uint64s.
std::uint64_t u64_at(const std::uint8_t* cdr, std::size_t n, std::size_t offset) noexcept {
  if (n < 4 + offset + 8) return 0;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= std::uint64_t{cdr[4 + offset + static_cast<std::size_t>(i)]} << (8 * i);
  return v;
}

}  // namespace

std::uint64_t frame_seq_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 0);  // Frame.trace.frame_seq
}

std::uint64_t trial_id_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 0);  // TrialControl.trial_id
}

std::uint64_t frame_exposure_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 8);  // Frame.trace.exposure_ns
}

std::uint64_t joint_state_stamp_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 6 * 8 + 8);  // after last_applied (a Trace) and seq
}

void JointStateFeed::add(std::uint64_t stamp_ns, const std::uint8_t* data, std::size_t size) {
  all_.push_back({stamp_ns, {data, data + size}});
}

void JointStateFeed::seal() {
  std::stable_sort(all_.begin(), all_.end(),
                   [](const Pending& a, const Pending& b) { return a.stamp_ns < b.stamp_ns; });
  next_ = 0;
}

}  // namespace tweezers::record
