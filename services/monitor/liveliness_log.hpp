#pragma once
// One log line when a topic's writers lose liveliness (a process died or stalled) and one
// when they are alive again, from the counters of successive reports: a restart shows in
// the monitor's log, not only in its counters. Plain data in; the caller owns the logger.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "services/monitor/report.hpp"

namespace tweezers::monitor {

struct LivelinessEvent {
  std::string topic;
  bool lost = false;             // false: regained
  std::uint64_t lost_count = 0;  // writers newly not alive (lost only)
  std::int32_t alive_writers = 0;
};

class LivelinessLog {
 public:
  // What changed since the previous call.
  std::vector<LivelinessEvent> update(const std::vector<TopicInput>& topics);

 private:
  struct Seen {
    std::uint64_t lost = 0;
    std::int32_t alive = 0;
    bool down = false;  // a loss not yet followed by as many writers alive as before it
    std::int32_t alive_before = 0;
  };
  std::map<std::string, Seen> seen_;
};

// "liveliness lost on 'vision/features': 1 writer not alive, 0 alive" and the like.
std::string describe(const LivelinessEvent& e);

}  // namespace tweezers::monitor
