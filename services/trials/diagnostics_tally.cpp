#include "services/trials/diagnostics_tally.hpp"

namespace tweezers::trials {

void DiagnosticsTally::set_topic_misses(const std::string& node, const std::string& topic,
                                        std::uint64_t n) {
  if (topic.rfind("r:", 0) == 0) misses_by_reader_[node + " " + topic] = n;
}

void DiagnosticsTally::set_counter(const std::string& node, const std::string& name,
                                   std::uint64_t value) {
  counters_[node + " " + name] = value;
}

std::uint64_t DiagnosticsTally::counter_total(const std::string& name) const {
  std::uint64_t total = 0;
  const std::string suffix = " " + name;
  for (const auto& [key, value] : counters_) {
    if (key.size() > suffix.size() &&
        key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
      total += value;
    }
  }
  return total;
}

void DiagnosticsTally::clear() {
  counters_.clear();
  misses_by_reader_.clear();
}

MissesDelta misses_since(const NamedTotals& before, const NamedTotals& now) {
  MissesDelta d;
  for (const auto& [reader, n] : now) {
    const auto it = before.find(reader);
    const std::uint64_t earlier = it == before.end() ? 0 : it->second;
    if (n > earlier) {
      d.by_reader[reader] = n - earlier;
      d.total += n - earlier;
    }
  }
  return d;
}

}  // namespace tweezers::trials
