#pragma once
// The order lockstep replay publishes a recording in (no DDS). The simulator writes frame
// k's joint state before frame k, and frame k+1's only once frame k was answered; the
// servo answers frame k's features only with a joint state stamped at or after its
// exposure, and takes one stamped after it as from the future. The recorder takes joint
// states by the transport and frames by data-sharing, so the file may hold them out of
// that order: replay puts frames and joint states back in stamp order (a joint state
// before the frame of the same stamp), releasing the earliest once a later one has been
// read (or `window` messages wait, or the file ended). Other topics keep the file's order.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "services/record/catalog.hpp"

namespace tweezers::record {

struct Pending {
  TopicKind kind = TopicKind::kFrame;
  std::uint16_t channel = 0;
  std::uint64_t log_time = 0;
  // Frames: the exposure stamp; joint states: stamp_ns; 0 for the rest.
  std::uint64_t stamp_ns = 0;
  std::vector<std::uint8_t> data;
};

class LockstepQueue {
 public:
  explicit LockstepQueue(std::size_t window = 32) : window_(window) {}
  void push(Pending p) { q_.push_back(std::move(p)); }
  void finish() noexcept { finished_ = true; }
  // The next message whose turn has come, or nullopt (push more, or finish()).
  std::optional<Pending> pop();
  bool empty() const noexcept { return q_.empty(); }
  std::size_t size() const noexcept { return q_.size(); }

 private:
  std::optional<Pending> take(std::size_t i);
  std::deque<Pending> q_;
  std::size_t window_;
  bool finished_ = false;
};

// Stamps read from a payload at their fixed CDR offsets (these types begin with fixed
// fields), without decoding the rest: a Frame's frame_seq and exposure_ns, a JointState's
// stamp_ns, a TrialControl's trial_id. 0 if the payload is too short.
std::uint64_t frame_seq_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t frame_exposure_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t joint_state_stamp_of(const std::uint8_t* cdr, std::size_t n) noexcept;
std::uint64_t trial_id_of(const std::uint8_t* cdr, std::size_t n) noexcept;

}  // namespace tweezers::record
