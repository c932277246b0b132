#pragma once
// Per-stage and end-to-end latency from the stamps every message carries (idl Trace):
// each stage fills its own field, so a stage's latency is the difference of two fields
// of one trace, measured where the later stamp was written. Valid on one host or under
// PTP; a trace with a field missing (0) or going backwards is counted as invalid, not
// recorded.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "common/latency_buckets.hpp"
#include "common/trace_stamps.hpp"
#include "services/monitor/histogram.hpp"

namespace tweezers::monitor {

// msgs::Trace as plain data (this library has no DDS in it), and the interval rule.
using common::stamp_delta;
using common::TraceStamps;

enum class Stage : std::size_t {
  kExposureToFrame,    // camera/frame: exposure start -> frame published
  kFrameToFeatures,    // vision/features: frame published -> features published
  kFeaturesToCommand,  // hand/joint_command: features published -> command published
  kCommandToApplied,   // hand/joint_state.last_applied: command published -> applied
  kEndToEnd,           // hand/joint_state.last_applied: exposure -> command applied
};
inline constexpr std::size_t kStageCount = 5;
std::string_view stage_name(Stage s) noexcept;

// Fixed-bound counts (common/latency_buckets.hpp) beside the fine histograms: Prometheus
// histograms need exact counts at their bounds, which the log-linear buckets do not have.
using LatencyBucketCounts = std::array<std::uint64_t, common::kLatencyBuckets>;

struct StageHistograms {
  LatencyHistogram period;  // since the last report
  LatencyHistogram total;   // since start
  LatencyBucketCounts period_buckets{};
  LatencyBucketCounts total_buckets{};
  std::uint64_t invalid = 0;
};

// Feeds traces as they arrive from each topic. Not thread-safe: the node serialises.
class StageLatencies {
 public:
  void on_frame(const TraceStamps& t) noexcept;
  void on_features(const TraceStamps& t) noexcept;
  void on_command(const TraceStamps& t) noexcept;
  // JointState.last_applied repeats at the state rate until the next command is
  // applied: only a new (frame_seq, applied_ns) is a new sample.
  void on_applied(const TraceStamps& t) noexcept;

  const StageHistograms& stage(Stage s) const noexcept {
    return stages_[static_cast<std::size_t>(s)];
  }
  void clear_period() noexcept;

 private:
  void add(Stage s, std::uint64_t earlier, std::uint64_t later) noexcept;
  std::array<StageHistograms, kStageCount> stages_{};
  std::uint64_t last_applied_seq_ = 0;
  std::uint64_t last_applied_ns_ = 0;
};

}  // namespace tweezers::monitor
