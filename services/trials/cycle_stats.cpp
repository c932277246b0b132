#include "services/trials/cycle_stats.hpp"

namespace tweezers::trials {

namespace {

void push_interval(std::vector<double>& out, std::uint64_t from, std::uint64_t to) {
  if (const auto d = common::stamp_delta(from, to)) out.push_back(static_cast<double>(*d) / 1e3);
}

}  // namespace

void CycleStats::add(const CycleStamps& s, bool starts_trial) {
  push_interval(tracker_us_, s.frame_pub_ns, s.features_pub_ns);
  push_interval(servo_us_, s.features_pub_ns, s.command_pub_ns);
  push_interval(command_us_, s.command_pub_ns, s.applied_ns);
  if (have_prev_ && !starts_trial && s.frame_seq == prev_.frame_seq + 1) {
    push_interval(sim_us_, prev_.applied_ns, s.frame_pub_ns);
    push_interval(cycle_us_, prev_.frame_pub_ns, s.frame_pub_ns);
  }
  prev_ = s;
  have_prev_ = true;
}

CycleBreakdown CycleStats::summarize() const {
  return {common::summarize(tracker_us_), common::summarize(servo_us_),
          common::summarize(command_us_), common::summarize(sim_us_), common::summarize(cycle_us_)};
}

}  // namespace tweezers::trials
