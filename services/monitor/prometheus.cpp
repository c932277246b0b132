#include "services/monitor/prometheus.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace tweezers::monitor {

std::string escape_label(std::string_view value) {
  std::string out;
  for (char c : value) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '"') {
      out += "\\\"";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::string sanitize_metric_name(std::string_view name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == ':';
    out += ok ? c : '_';
  }
  if (!out.empty() && out[0] >= '0' && out[0] <= '9') out.insert(out.begin(), '_');
  return out;
}

namespace {

class Writer {
 public:
  void family(const char* name, const char* type, const char* help) {
    out_ += "# HELP ";
    out_ += name;
    out_ += ' ';
    out_ += help;
    out_ += "\n# TYPE ";
    out_ += name;
    out_ += ' ';
    out_ += type;
    out_ += '\n';
  }
  // labels: already formatted 'a="x",b="y"' (may be empty).
  void sample(const std::string& name, const std::string& labels, double value) {
    out_ += name;
    if (!labels.empty()) out_ += "{" + labels + "}";
    out_ += ' ';
    if (std::isnan(value)) {
      out_ += "NaN";
    } else {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.9g", value);
      out_ += buf;
    }
    out_ += '\n';
  }
  void sample(const std::string& name, const std::string& labels, std::uint64_t value) {
    out_ += name;
    if (!labels.empty()) out_ += "{" + labels + "}";
    out_ += ' ' + std::to_string(value) + '\n';
  }
  // A histogram's cumulative _bucket series (le in seconds), _sum and _count.
  void histogram(const std::string& name, const std::string& labels,
                 const LatencyBucketCounts& counts, double sum_s) {
    std::uint64_t cumulative = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
      cumulative += counts[i];
      char le[32];
      if (i < common::kLatencyBounds) {
        std::snprintf(le, sizeof le, "%.9g",
                      static_cast<double>(common::kLatencyBoundsNs[i]) / 1e9);
      } else {
        std::snprintf(le, sizeof le, "+Inf");
      }
      sample(name + "_bucket", labels + ",le=\"" + le + "\"", cumulative);
    }
    sample(name + "_sum", labels, sum_s);
    sample(name + "_count", labels, cumulative);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string label(const char* key, std::string_view value) {
  return std::string(key) + "=\"" + escape_label(value) + "\"";
}

// Deadline misses per topic, reader and cause (Report::readers): every cause appears on
// every reader, at 0 too, so rate() over a cause starts from the reader's first report.
void write_deadline_misses(Writer& w, const Report& r) {
  w.family("tweezers_deadline_misses_total", "counter",
           "Deadline misses per topic, reader (monitor or node) and cause: the monitor's "
           "readers in deadline periods of arrival gaps, a node's by DDS's count.");
  for (const auto& m : r.readers) {
    const std::string where = label("topic", m.topic) + "," + label("reader", m.reader) + ",";
    for (std::size_t c = 0; c < kMissCauseCount; ++c) {
      w.sample("tweezers_deadline_misses_total",
               where + label("cause", miss_cause_name(static_cast<MissCause>(c))), m.by_cause[c]);
    }
  }
  w.family("tweezers_deadline_misses_machine_stall_total", "counter",
           "Of tweezers_deadline_misses_total, per topic and reader, those during a machine stall "
           "(the monitor's stall witness; a node's matched against the monitor's).");
  for (const auto& m : r.readers) {
    w.sample("tweezers_deadline_misses_machine_stall_total",
             label("topic", m.topic) + "," + label("reader", m.reader), m.machine_stall);
  }
  w.family("tweezers_deadline_miss_events_total", "counter",
           "Arrival gaps longer than the deadline at the monitor's readers, per topic and cause.");
  for (const auto& t : r.misses.topics) {
    const std::string where = label("topic", t.topic) + ",";
    for (std::size_t c = 0; c < kMissCauseCount; ++c) {
      w.sample("tweezers_deadline_miss_events_total",
               where + label("cause", miss_cause_name(static_cast<MissCause>(c))), t.events[c]);
    }
  }
  w.family("tweezers_deadline_miss_events_within_timer_floor_total", "counter",
           "Of those, gaps late by no more than the timer floor (not lateness of the cell).");
  for (const auto& t : r.misses.topics) {
    w.sample("tweezers_deadline_miss_events_within_timer_floor_total", label("topic", t.topic),
             t.within_timer_floor);
  }
  w.family("tweezers_deadline_miss_events_machine_stall_total", "counter",
           "Of those, gaps the stall witness saw a CPU stopped for at least as long as late.");
  for (const auto& t : r.misses.topics) {
    w.sample("tweezers_deadline_miss_events_machine_stall_total", label("topic", t.topic),
             t.machine_stall);
  }
  w.family("tweezers_deadline_miss_events_cell_total", "counter",
           "Of those, gaps beyond the timer floor and not a machine stall: the cell's lateness.");
  for (const auto& t : r.misses.topics) {
    w.sample("tweezers_deadline_miss_events_cell_total", label("topic", t.topic), t.cell);
  }
  w.family("tweezers_machine_stalls_total", "counter",
           "Wake-ups of the monitor's per-CPU stall witness late by more than its threshold.");
  w.sample("tweezers_machine_stalls_total", "", r.misses.stalls);
  w.family("tweezers_monitor_timer_floor_seconds", "gauge",
           "p99 wake-up lateness of the monitor's timers, measured at its start.");
  w.sample("tweezers_monitor_timer_floor_seconds", "", r.misses.timer_floor_us / 1e6);
}

void write_topics(Writer& w, const Report& r) {
  struct TopicMetric {
    const char* name;
    const char* type;
    const char* help;
    double (*get)(const TopicReport&);
  };
  static const TopicMetric kTopic[] = {
      {"tweezers_topic_samples_total", "counter", "Samples the monitor took from the topic.",
       [](const TopicReport& t) { return static_cast<double>(t.total.samples); }},
      {"tweezers_topic_rate_hz", "gauge", "Sample rate over the last report period.",
       [](const TopicReport& t) { return t.rate_hz; }},
      {"tweezers_topic_deadline_seconds", "gauge",
       "Requested deadline period of the monitor's reader (0: none).",
       [](const TopicReport& t) { return t.deadline_ms / 1e3; }},
      {"tweezers_topic_deadline_missed_total", "counter",
       "Requested-deadline misses counted by DDS on the monitor's reader.",
       [](const TopicReport& t) { return static_cast<double>(t.total.deadline_missed); }},
      {"tweezers_topic_gap_missed_periods_total", "counter",
       "Deadline periods without a sample, from arrival times at the monitor.",
       [](const TopicReport& t) { return static_cast<double>(t.gap_missed); }},
      {"tweezers_topic_max_gap_seconds", "gauge", "Longest time between two samples.",
       [](const TopicReport& t) { return t.max_gap_ms / 1e3; }},
      {"tweezers_topic_liveliness_changes_total", "counter",
       "Liveliness changes of the topic's writers.",
       [](const TopicReport& t) { return static_cast<double>(t.total.liveliness_changes); }},
      {"tweezers_topic_alive_writers", "gauge", "Writers currently alive on the topic.",
       [](const TopicReport& t) { return static_cast<double>(t.total.alive_writers); }},
      {"tweezers_topic_samples_lost_total", "counter", "Samples DDS reports lost.",
       [](const TopicReport& t) { return static_cast<double>(t.total.samples_lost); }},
      {"tweezers_topic_malformed_total", "counter",
       "Samples that failed to deserialize or broke their bounds.",
       [](const TopicReport& t) { return static_cast<double>(t.total.malformed); }},
      {"tweezers_topic_incompatible_qos_total", "counter",
       "Writers the monitor's reader refused for their QoS (a longer offered deadline).",
       [](const TopicReport& t) { return static_cast<double>(t.total.incompatible_qos); }},
  };
  for (const auto& m : kTopic) {
    w.family(m.name, m.type, m.help);
    for (const auto& t : r.topics) w.sample(m.name, label("topic", t.topic), m.get(t));
  }
}

void write_stages(Writer& w, const Report& r) {
  w.family("tweezers_stage_latency_seconds", "histogram",
           "Per-stage and end-to-end latency from the message stamps since start (one host or "
           "PTP).");
  for (const auto& s : r.stages) {
    w.histogram("tweezers_stage_latency_seconds", label("stage", s.stage), s.total_buckets,
                s.total.sum_s);
  }
  w.family("tweezers_stage_invalid_stamps_total", "counter",
           "Traces with a stamp missing or out of order for the stage.");
  for (const auto& s : r.stages) {
    w.sample("tweezers_stage_invalid_stamps_total", label("stage", s.stage), s.invalid);
  }
}

void write_node_loops(Writer& w, const Report& r) {
  w.family("tweezers_node_diagnostics_age_seconds", "gauge",
           "Time since the node's last system/diagnostics sample.");
  for (const auto& n : r.nodes) {
    w.sample("tweezers_node_diagnostics_age_seconds", label("node", n.node), n.age_s);
  }
  w.family("tweezers_node_loop_iterations_total", "counter", "Iterations of the node's loop.");
  for (const auto& n : r.nodes) {
    w.sample("tweezers_node_loop_iterations_total", label("node", n.node), n.loop_iterations);
  }
  w.family("tweezers_node_loop_overruns_total", "counter", "Overruns of the node's loop.");
  for (const auto& n : r.nodes) {
    w.sample("tweezers_node_loop_overruns_total", label("node", n.node), n.loop_overruns);
  }
  w.family("tweezers_node_loop_lateness_seconds", "histogram",
           "Wake-up lateness of the node's loop since the node started.");
  for (const auto& n : r.nodes) {
    if (n.loop_iterations == 0) continue;  // a node without a loop has no lateness
    w.histogram("tweezers_node_loop_lateness_seconds", label("node", n.node),
                n.loop_lateness_buckets, n.loop_lateness_sum_s);
  }
}

void write_node_endpoints(Writer& w, const Report& r) {
  w.family("tweezers_node_topic_deadline_missed_total", "counter",
           "Deadline misses a node counted on its own endpoints.");
  for (const auto& n : r.nodes) {
    for (const auto& t : n.topics) {
      w.sample("tweezers_node_topic_deadline_missed_total",
               label("node", n.node) + "," + label("topic", t.topic) + "," +
                   label("endpoint", t.is_writer ? "writer" : "reader"),
               t.deadline_missed);
    }
  }
  w.family("tweezers_node_topic_samples_total", "counter",
           "Samples a node wrote or took on its own endpoints.");
  for (const auto& n : r.nodes) {
    for (const auto& t : n.topics) {
      w.sample("tweezers_node_topic_samples_total",
               label("node", n.node) + "," + label("topic", t.topic) + "," +
                   label("endpoint", t.is_writer ? "writer" : "reader"),
               t.samples);
    }
  }
  w.family("tweezers_node_events_total", "counter", "Named event counters of every node.");
  for (const auto& n : r.nodes) {
    for (const auto& [name, value] : n.counters) {
      // A node's "matched w:topic" entries are match counts, not events.
      if (name.rfind("matched ", 0) == 0) continue;
      w.sample("tweezers_node_events_total", label("node", n.node) + "," + label("name", name),
               value);
    }
  }
}

}  // namespace

std::string format_prometheus(const Report& r) {
  Writer w;
  w.family("tweezers_monitor_uptime_seconds", "gauge", "Time since the monitor started.");
  w.sample("tweezers_monitor_uptime_seconds", "", r.uptime_s);
  write_topics(w, r);
  write_stages(w, r);
  write_node_loops(w, r);
  write_deadline_misses(w, r);
  write_node_endpoints(w, r);
  return w.take();
}

}  // namespace tweezers::monitor
