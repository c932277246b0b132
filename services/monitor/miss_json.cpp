#include "services/monitor/miss_json.hpp"

#include <algorithm>
#include <string>

namespace tweezers::monitor {

namespace {

void write_by_cause(common::JsonWriter& j, const std::array<std::uint64_t, kMissCauseCount>& n) {
  j.begin_object();
  for (std::size_t c = 0; c < kMissCauseCount; ++c) {
    j.key(miss_cause_name(static_cast<MissCause>(c))).value(n[c]);
  }
  j.end_object();
}

void write_event(common::JsonWriter& j, const MissSummary& m, const MissEvent& e) {
  const std::string& topic = e.topic < m.topics.size() ? m.topics[e.topic].topic : m.reader;
  j.begin_object().key("topic").value(topic).key("reader").value(m.reader);
  j.key("cause").value(miss_cause_name(e.cause));
  j.key("gap_ms").value(e.gap_ms).key("periods").value(e.periods);
  j.key("excess_us").value(e.excess_us).key("within_timer_floor").value(e.within_timer_floor);
  j.key("machine_stall").value(e.machine_stall).key("stalled_us").value(e.stalled_us);
  j.key("trial_id").value(e.trial_id).key("in_trial").value(e.in_trial);
  j.key("since_trial_start_ms").value(e.since_start_ms);
  j.key("since_trial_stop_ms").value(e.since_stop_ms);
  j.end_object();
}

}  // namespace

void write_miss_summary(common::JsonWriter& j, const MissSummary& m, std::size_t recent_max) {
  j.begin_object().key("reader").value(m.reader).key("timer_floor_us").value(m.timer_floor_us);
  j.key("stall_witness").begin_object().key("running").value(m.stalls_watched);
  j.key("error").value(m.stall_witness).key("stalls").value(m.stalls);
  j.key("longest_ms").value(m.longest_stall_ms).end_object();
  j.key("events").value(m.events_total);
  j.key("topics").begin_array();
  for (const auto& t : m.topics) {
    j.begin_object().key("topic").value(t.topic).key("events");
    write_by_cause(j, t.events);
    j.key("periods");
    write_by_cause(j, t.periods);
    j.key("within_timer_floor").value(t.within_timer_floor).key("in_trial").value(t.in_trial);
    j.key("machine_stall").value(t.machine_stall).key("cell").value(t.cell);
    j.key("longest");
    if (t.longest.periods > 0) {
      write_event(j, m, t.longest);
    } else {
      j.null();
    }
    j.end_object();
  }
  j.end_array().key("recent").begin_array();
  const std::size_t from = m.recent.size() > recent_max ? m.recent.size() - recent_max : 0;
  for (std::size_t i = from; i < m.recent.size(); ++i) write_event(j, m, m.recent[i]);
  j.end_array().end_object();
}

void write_reader_misses(common::JsonWriter& j, const std::vector<ReaderMisses>& readers) {
  j.begin_array();
  for (const auto& r : readers) {
    j.begin_object().key("topic").value(r.topic).key("reader").value(r.reader);
    j.key("missed").value(r.missed).key("machine_stall").value(r.machine_stall).key("causes");
    write_by_cause(j, r.by_cause);
    j.end_object();
  }
  j.end_array();
}

}  // namespace tweezers::monitor
