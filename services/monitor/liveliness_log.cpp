#include "services/monitor/liveliness_log.hpp"

namespace tweezers::monitor {

std::vector<LivelinessEvent> LivelinessLog::update(const std::vector<TopicInput>& topics) {
  std::vector<LivelinessEvent> out;
  for (const TopicInput& t : topics) {
    const auto [it, first] = seen_.try_emplace(t.topic);
    Seen& s = it->second;
    const std::uint64_t lost = t.counters.liveliness_lost;
    const std::int32_t alive = t.counters.alive_writers;
    if (!first && lost > s.lost) {
      if (!s.down) s.alive_before = s.alive;
      s.down = true;
      out.push_back({t.topic, true, lost - s.lost, alive});
    } else if (s.down && alive >= s.alive_before && alive > 0) {
      s.down = false;
      out.push_back({t.topic, false, 0, alive});
    }
    s.lost = lost;
    s.alive = alive;
  }
  return out;
}

std::string describe(const LivelinessEvent& e) {
  if (e.lost) {
    return "liveliness lost on '" + e.topic + "': " + std::to_string(e.lost_count) +
           (e.lost_count == 1 ? " writer" : " writers") + " not alive, " +
           std::to_string(e.alive_writers) + " alive";
  }
  return "liveliness regained on '" + e.topic + "': " + std::to_string(e.alive_writers) +
         (e.alive_writers == 1 ? " writer" : " writers") + " alive";
}

}  // namespace tweezers::monitor
