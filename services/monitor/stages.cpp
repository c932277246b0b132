#include "services/monitor/stages.hpp"

namespace tweezers::monitor {

std::string_view stage_name(Stage s) noexcept {
  switch (s) {
    case Stage::kExposureToFrame:
      return "exposure_to_frame";
    case Stage::kFrameToFeatures:
      return "frame_to_features";
    case Stage::kFeaturesToCommand:
      return "features_to_command";
    case Stage::kCommandToApplied:
      return "command_to_applied";
    case Stage::kEndToEnd:
      return "end_to_end";
  }
  return "?";
}

void StageLatencies::add(Stage s, std::uint64_t earlier, std::uint64_t later) noexcept {
  auto& h = stages_[static_cast<std::size_t>(s)];
  if (const auto d = stamp_delta(earlier, later)) {
    h.period.record(*d);
    h.total.record(*d);
    const std::size_t b = common::latency_bucket(*d);
    ++h.period_buckets[b];
    ++h.total_buckets[b];
  } else {
    ++h.invalid;
  }
}

void StageLatencies::on_frame(const TraceStamps& t) noexcept {
  add(Stage::kExposureToFrame, t.exposure_ns, t.frame_pub_ns);
}

void StageLatencies::on_features(const TraceStamps& t) noexcept {
  add(Stage::kFrameToFeatures, t.frame_pub_ns, t.features_pub_ns);
}

void StageLatencies::on_command(const TraceStamps& t) noexcept {
  add(Stage::kFeaturesToCommand, t.features_pub_ns, t.command_pub_ns);
}

void StageLatencies::on_applied(const TraceStamps& t) noexcept {
  if (t.applied_ns == 0) return;  // nothing applied yet: not a sample at all
  if (t.frame_seq == last_applied_seq_ && t.applied_ns == last_applied_ns_) return;
  last_applied_seq_ = t.frame_seq;
  last_applied_ns_ = t.applied_ns;
  add(Stage::kCommandToApplied, t.command_pub_ns, t.applied_ns);
  add(Stage::kEndToEnd, t.exposure_ns, t.applied_ns);
}

void StageLatencies::clear_period() noexcept {
  for (auto& s : stages_) {
    s.period.clear();
    s.period_buckets.fill(0);
  }
}

}  // namespace tweezers::monitor
