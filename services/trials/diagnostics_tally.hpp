#pragma once
// What the pipeline's nodes last reported in their diagnostics, as the trial runner keeps
// it: each node's counters and each reader's deadline misses, keyed "node name". The
// nodes publish totals, so the latest report of a node replaces its earlier one; what a
// scenario added is the difference between two looks. Plain data, no DDS.
#include <cstdint>
#include <map>
#include <string>

namespace tweezers::trials {

using NamedTotals = std::map<std::string, std::uint64_t>;

class DiagnosticsTally {
 public:
  // A topic's deadline misses as its node reported them; only readers ("r:topic") count.
  void set_topic_misses(const std::string& node, const std::string& topic, std::uint64_t n);
  void set_counter(const std::string& node, const std::string& name, std::uint64_t value);
  // The counter `name` summed over the nodes that report it.
  std::uint64_t counter_total(const std::string& name) const;
  // Deadline misses per reader ("node r:topic").
  const NamedTotals& misses_by_reader() const { return misses_by_reader_; }
  // Every counter ("node name").
  const NamedTotals& counters() const { return counters_; }
  // Forgets every node (a pipeline that was stopped).
  void clear();

 private:
  NamedTotals misses_by_reader_;
  NamedTotals counters_;
};

// The misses counted between two looks at misses_by_reader(): per reader that gained
// any, and in all.
struct MissesDelta {
  std::uint64_t total = 0;
  NamedTotals by_reader;
};
MissesDelta misses_since(const NamedTotals& before, const NamedTotals& now);

}  // namespace tweezers::trials
