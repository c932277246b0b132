#pragma once
// The order lockstep replay publishes joint states in (no DDS). The simulator writes frame
// k's joint state just before frame k, and frame k+1's only once frame k was answered;
// the servo answers frame k's features only with a joint state stamped at or after its
// exposure, and takes one stamped after it as from the future. The recorder takes joint
// states by the transport and frames by data-sharing, on threads the pipeline's
// real-time ones may starve, so the file can hold them far apart. Replay therefore reads
// a recording's joint states first (small), in stamp order, and before each frame
// publishes those stamped up to its exposure.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tweezers::record {

struct Pending {
  std::uint64_t stamp_ns = 0;
  std::vector<std::uint8_t> data;
};

class JointStateFeed {
 public:
  void add(std::uint64_t stamp_ns, const std::uint8_t* data, std::size_t size);
  // Sorts what was added by stamp (stable: equal stamps keep the file's order).
  void seal();
  // Calls fn(const Pending&) for each joint state not yet given stamped up to stamp_ns.
  template <class Fn>
  void take_until(std::uint64_t stamp_ns, Fn&& fn) {
    while (next_ < all_.size() && all_[next_].stamp_ns <= stamp_ns) fn(all_[next_++]);
  }
  template <class Fn>
  void take_rest(Fn&& fn) {
    while (next_ < all_.size()) fn(all_[next_++]);
  }
  std::size_t size() const noexcept { return all_.size(); }

 private:
  std::vector<Pending> all_;
  std::size_t next_ = 0;
};

// Stamps read from a payload at their fixed CDR offsets (these types begin with fixed
// fields), without decoding the rest: a Frame's frame_seq and exposure_ns, a JointState's
// stamp_ns, a TrialControl's trial_id. 0 if the payload is too short.
std::uint64_t frame_seq_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t frame_exposure_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t joint_state_stamp_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t trial_id_of(const std::uint8_t* cdr, std::size_t n) noexcept;

}  // namespace tweezers::record
