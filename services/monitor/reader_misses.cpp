#include "services/monitor/reader_misses.hpp"

#include <algorithm>
#include <set>

#include "services/monitor/report.hpp"

namespace tweezers::monitor {

namespace {

constexpr auto kWriter = static_cast<std::size_t>(MissCause::kWriterLate);
constexpr auto kElsewhere = static_cast<std::size_t>(MissCause::kDeliveryOrReader);
constexpr auto kUnseen = static_cast<std::size_t>(MissCause::kUnexplained);

}  // namespace

std::uint64_t ReaderMissTable::growth(std::map<std::string, std::uint64_t>& seen,
                                      const std::string& topic, std::uint64_t total) {
  const std::uint64_t before = seen[topic];
  seen[topic] = total;
  return total >= before ? total - before : 0;
}

std::vector<ReaderMisses> ReaderMissTable::update(const MissSummary& monitor,
                                                  const std::vector<NodeReport>& nodes) {
  std::vector<ReaderMisses> out;
  std::set<std::pair<std::string, std::string>> seen;
  std::map<std::string, std::uint64_t> writer_late_now;  // this period's, per topic
  std::map<std::string, std::uint64_t> stall_now;
  for (const auto& t : monitor.topics) {
    ReaderMisses m{t.topic, monitor.reader, 0, t.periods, t.machine_stall_periods};
    for (const auto n : t.periods) m.missed += n;
    writer_late_now[t.topic] = growth(writer_late_seen_, t.topic, t.periods[kWriter]);
    stall_now[t.topic] = growth(stall_seen_, t.topic, t.machine_stall_periods);
    if (seen.emplace(t.topic, monitor.reader).second) out.push_back(std::move(m));
  }
  for (const auto& n : nodes) {
    for (const auto& t : n.topics) {
      if (t.is_writer || !seen.emplace(t.topic, n.node).second) continue;
      NodeReader& r = nodes_[{n.node, t.topic}];
      // A restarted node counts from 0 again.
      std::uint64_t fresh =
          t.deadline_missed >= r.last_count ? t.deadline_missed - r.last_count : t.deadline_missed;
      r.last_count = t.deadline_missed;
      if (!r.known) {
        r.known = true;
        r.by_cause[kUnseen] += fresh;
        fresh = 0;
      }
      const std::uint64_t now = writer_late_now[t.topic];
      r.credit = std::min(r.credit + now, now + writer_late_before_[t.topic]);
      const std::uint64_t writer = std::min(fresh, r.credit);
      r.credit -= writer;
      r.by_cause[kWriter] += writer;
      r.by_cause[kElsewhere] += fresh - writer;
      const std::uint64_t stalled_now = stall_now[t.topic];
      r.stall_credit = std::min(r.stall_credit + stalled_now, stalled_now + stall_before_[t.topic]);
      const std::uint64_t stalled = std::min(fresh, r.stall_credit);
      r.stall_credit -= stalled;
      r.machine_stall += stalled;
      ReaderMisses m{t.topic, n.node, 0, r.by_cause, r.machine_stall};
      for (const auto c : r.by_cause) m.missed += c;
      out.push_back(std::move(m));
    }
  }
  writer_late_before_ = std::move(writer_late_now);
  stall_before_ = std::move(stall_now);
  return out;
}

}  // namespace tweezers::monitor
