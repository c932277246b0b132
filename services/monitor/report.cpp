#include "services/monitor/report.hpp"

#include <algorithm>
#include <cstdio>

#include "common/json.hpp"
#include "services/monitor/miss_json.hpp"

namespace tweezers::monitor {

LatencySummary summarize(const LatencyHistogram& h) noexcept {
  LatencySummary s;
  s.count = h.count();
  if (s.count == 0) return s;
  s.mean_us = h.mean() / 1e3;
  s.p50_us = static_cast<double>(h.percentile(0.50)) / 1e3;
  s.p99_us = static_cast<double>(h.percentile(0.99)) / 1e3;
  s.max_us = static_cast<double>(h.max()) / 1e3;
  s.sum_s = h.sum() / 1e9;
  return s;
}

std::uint64_t misses_beyond_timer_floor(const MissSummary& m) noexcept {
  std::uint64_t n = 0;
  for (const auto& t : m.topics) {
    std::uint64_t events = 0;
    for (const auto e : t.events) events += e;
    n += events - std::min(events, t.within_timer_floor);
  }
  return n;
}

std::uint64_t cell_misses(const MissSummary& m) noexcept {
  std::uint64_t n = 0;
  for (const auto& t : m.topics) n += t.cell;
  return n;
}

NodeTopicHealth split_endpoint(const std::string& name) {
  NodeTopicHealth t;
  if (name.size() > 2 && (name[0] == 'r' || name[0] == 'w') && name[1] == ':') {
    t.topic = name.substr(2);
    t.is_writer = name[0] == 'w';
  } else {
    t.topic = name;
  }
  return t;
}

ReportBuilder::ReportBuilder(const MonitorConfig& config, std::uint64_t start_ns)
    : config_(config), start_ns_(start_ns), last_ns_(start_ns) {}

Report ReportBuilder::build(std::uint64_t now_ns, const std::vector<TopicInput>& topics,
                            const StageLatencies& stages, std::vector<NodeReport> nodes,
                            bool final) {
  Report r;
  r.stamp_ns = now_ns;
  r.final = final;
  r.uptime_s = now_ns > start_ns_ ? static_cast<double>(now_ns - start_ns_) / 1e9 : 0.0;
  r.period_s = now_ns > last_ns_ ? static_cast<double>(now_ns - last_ns_) / 1e9 : 0.0;
  for (const auto& in : topics) {
    TopicReport t;
    t.topic = in.topic;
    const TopicDeadline* d = config_.find(in.topic);
    t.deadline_ms = d ? static_cast<double>(d->deadline_ns) / 1e6 : 0.0;
    t.total = in.counters;
    const TopicCounters before = last_[in.topic];
    t.samples_period = in.counters.samples - std::min(before.samples, in.counters.samples);
    t.deadline_missed_period =
        in.counters.deadline_missed - std::min(before.deadline_missed, in.counters.deadline_missed);
    t.rate_hz = rate_hz(before.samples, in.counters.samples, last_ns_, now_ns);
    t.mean_rate_hz = rate_hz(0, in.counters.samples, start_ns_, now_ns);
    // A silence still going on counts only while a writer is alive: after the last one
    // has gone it is a liveliness event, not a run of missed deadlines.
    const std::uint64_t silence_until = in.counters.alive_writers > 0 ? now_ns : 0;
    t.gap_missed = in.gaps.missed(silence_until);
    t.max_gap_ms = static_cast<double>(in.gaps.max_gap_ns(silence_until)) / 1e6;
    last_[in.topic] = in.counters;
    r.topics.push_back(std::move(t));
  }
  for (std::size_t i = 0; i < kStageCount; ++i) {
    const auto s = static_cast<Stage>(i);
    const StageHistograms& h = stages.stage(s);
    r.stages.push_back({std::string(stage_name(s)), summarize(h.period), summarize(h.total),
                        h.invalid, h.period_buckets, h.total_buckets});
  }
  for (auto& n : nodes) {
    n.age_s = now_ns > n.received_ns ? static_cast<double>(now_ns - n.received_ns) / 1e9 : 0.0;
  }
  r.nodes = std::move(nodes);
  last_ns_ = now_ns;
  return r;
}

namespace {

void write_latency(common::JsonWriter& j, const LatencySummary& s) {
  j.begin_object().key("count").value(s.count).key("mean_us").value(s.mean_us);
  j.key("p50_us").value(s.p50_us).key("p99_us").value(s.p99_us).key("max_us").value(s.max_us);
  j.end_object();
}

}  // namespace

std::string to_json(const Report& r) {
  common::JsonWriter j;
  j.begin_object().key("stamp_ns").value(r.stamp_ns).key("uptime_s").value(r.uptime_s);
  j.key("period_s").value(r.period_s).key("final").value(r.final);
  j.key("time_base").value(r.time_base);
  j.key("latency_note")
      .value(
          "stamps are on $TWEEZERS_CLOCK: monotonic compares on one host only, tai across "
          "hosts under PTP");
  j.key("topics").begin_array();
  for (const auto& t : r.topics) {
    j.begin_object().key("topic").value(t.topic).key("deadline_ms").value(t.deadline_ms);
    j.key("rate_hz").value(t.rate_hz).key("mean_rate_hz").value(t.mean_rate_hz);
    j.key("samples").value(t.total.samples).key("samples_period").value(t.samples_period);
    j.key("deadline_missed").value(t.total.deadline_missed);
    j.key("deadline_missed_period").value(t.deadline_missed_period);
    j.key("gap_missed").value(t.gap_missed).key("max_gap_ms").value(t.max_gap_ms);
    j.key("liveliness_changes").value(t.total.liveliness_changes);
    j.key("liveliness_lost").value(t.total.liveliness_lost);
    j.key("alive_writers").value(t.total.alive_writers).key("matched").value(t.total.matched);
    j.key("samples_lost").value(t.total.samples_lost).key("malformed").value(t.total.malformed);
    j.key("incompatible_qos").value(t.total.incompatible_qos);
    j.end_object();
  }
  j.end_array().key("stages").begin_array();
  for (const auto& s : r.stages) {
    j.begin_object().key("stage").value(s.stage).key("invalid").value(s.invalid);
    j.key("period");
    write_latency(j, s.period);
    j.key("total");
    write_latency(j, s.total);
    j.end_object();
  }
  j.end_array().key("nodes").begin_array();
  for (const auto& n : r.nodes) {
    j.begin_object().key("node").value(n.node).key("age_s").value(n.age_s);
    j.key("loop_iterations").value(n.loop_iterations).key("loop_overruns").value(n.loop_overruns);
    j.key("loop_period_us").value(n.loop_period_us);
    j.key("loop_lateness_p99_us").value(n.loop_lateness_p99_us);
    j.key("loop_lateness_max_us").value(n.loop_lateness_max_us);
    j.key("topics").begin_array();
    for (const auto& t : n.topics) {
      j.begin_object()
          .key("topic")
          .value(t.topic)
          .key("endpoint")
          .value(t.is_writer ? "writer" : "reader");
      j.key("samples").value(t.samples).key("deadline_missed").value(t.deadline_missed);
      j.key("liveliness_lost").value(t.liveliness_lost);
      j.key("liveliness_changes").value(t.liveliness_changes);
      j.key("samples_lost").value(t.samples_lost).key("malformed").value(t.malformed);
      j.end_object();
    }
    j.end_array().key("counters").begin_object();
    for (const auto& [name, value] : n.counters) j.key(name).value(value);
    j.end_object().end_object();
  }
  j.end_array();
  // The latest misses one by one: the last 16 per line, and every one the log keeps in
  // the final report.
  j.key("deadline_misses_beyond_timer_floor").value(misses_beyond_timer_floor(r.misses));
  j.key("deadline_misses_cell").value(cell_misses(r.misses));
  j.key("misses");
  write_miss_summary(j, r.misses, r.final ? r.misses.recent.size() : 16);
  j.key("readers");
  write_reader_misses(j, r.readers);
  if (!r.provenance_json.empty()) j.key("provenance").raw(r.provenance_json);
  j.end_object();
  return j.str();
}

std::string format_table(const Report& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "tweezers-monitor  up %.1f s  (latency: one host or PTP)\n\n",
                r.uptime_s);
  out += line;
  std::snprintf(line, sizeof line, "%-20s %9s %8s %9s %9s %8s %6s %6s %6s\n", "topic", "rate Hz",
                "dl ms", "missed", "gap-miss", "max gap", "alive", "lost", "bad");
  out += line;
  for (const auto& t : r.topics) {
    char deadline[16] = "-";
    if (t.deadline_ms > 0.0) std::snprintf(deadline, sizeof deadline, "%.2f", t.deadline_ms);
    std::snprintf(line, sizeof line, "%-20s %9.1f %8s %9llu %9llu %8.1f %6d %6llu %6llu\n",
                  t.topic.c_str(), t.rate_hz, deadline,
                  static_cast<unsigned long long>(t.total.deadline_missed),
                  static_cast<unsigned long long>(t.gap_missed), t.max_gap_ms,
                  t.total.alive_writers, static_cast<unsigned long long>(t.total.samples_lost),
                  static_cast<unsigned long long>(t.total.malformed));
    out += line;
  }
  std::snprintf(line, sizeof line, "\n%-20s %8s %9s %9s %9s   %9s %9s %7s\n", "stage [us]", "n",
                "p50", "p99", "max", "all p99", "all max", "invalid");
  out += line;
  for (const auto& s : r.stages) {
    std::snprintf(line, sizeof line, "%-20s %8llu %9.1f %9.1f %9.1f   %9.1f %9.1f %7llu\n",
                  s.stage.c_str(), static_cast<unsigned long long>(s.period.count), s.period.p50_us,
                  s.period.p99_us, s.period.max_us, s.total.p99_us, s.total.max_us,
                  static_cast<unsigned long long>(s.invalid));
    out += line;
  }
  std::snprintf(line, sizeof line, "\n%-20s %12s %14s %12s %12s  (timer floor %.0f us)\n",
                "misses by cause", "writer_late", "delivery_late", "reader_busy", "unexplained",
                r.misses.timer_floor_us);
  out += line;
  for (const auto& t : r.misses.topics) {
    const auto at = [&](MissCause c) {
      return static_cast<unsigned long long>(t.events[static_cast<std::size_t>(c)]);
    };
    std::snprintf(line, sizeof line, "%-20s %12llu %14llu %12llu %12llu\n", t.topic.c_str(),
                  at(MissCause::kWriterLate), at(MissCause::kDeliveryLate),
                  at(MissCause::kReaderBusy), at(MissCause::kUnexplained));
    out += line;
  }
  std::snprintf(line, sizeof line, "\n%-16s %7s %10s %9s %10s %10s  %s\n", "node", "age s",
                "loop iter", "overruns", "late p99", "late max", "deadline misses (own endpoints)");
  out += line;
  for (const auto& n : r.nodes) {
    std::string misses;
    for (const auto& t : n.topics) {
      if (t.deadline_missed == 0) continue;
      // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on the chained operator+.
      if (!misses.empty()) misses += ' ';
      misses += t.is_writer ? "w:" : "r:";
      misses += t.topic;
      misses += '=';
      misses += std::to_string(t.deadline_missed);
    }
    std::snprintf(line, sizeof line, "%-16s %7.1f %10llu %9llu %10.1f %10.1f  %s\n", n.node.c_str(),
                  n.age_s, static_cast<unsigned long long>(n.loop_iterations),
                  static_cast<unsigned long long>(n.loop_overruns), n.loop_lateness_p99_us,
                  n.loop_lateness_max_us, misses.empty() ? "-" : misses.c_str());
    out += line;
  }
  return out;
}

}  // namespace tweezers::monitor
