// Prometheus text formatting on plain data, and the text as Prometheus's own tooling
// reads it (promtool check metrics).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "services/monitor/prometheus.hpp"
#include "tests/support/test_env.hpp"

namespace m = tweezers::monitor;

namespace {

m::Report sample_report() {
  m::Report r;
  r.uptime_s = 12.5;
  m::TopicReport t;
  t.topic = "vision/features";
  t.deadline_ms = 4.0;
  t.rate_hz = 499.5;
  t.total.samples = 6000;
  t.total.deadline_missed = 12;
  t.total.alive_writers = 1;
  t.gap_missed = 11;
  r.topics.push_back(t);
  m::StageReport s;
  s.stage = "end_to_end";
  s.total = {1000, 640.0, 620.0, 910.0, 1500.0, 0.64};
  s.total_buckets = {0, 0, 0, 0, 100, 800, 90, 10, 0, 0, 0, 0};
  r.stages.push_back(s);
  m::NodeReport n;
  n.node = "trac\"ker";  // quotes must be escaped in labels
  n.loop_overruns = 2;
  n.loop_iterations = 60;
  n.loop_lateness_buckets = {50, 5, 3, 0, 0, 0, 0, 0, 0, 1, 0, 1};
  n.loop_lateness_sum_s = 0.25;
  n.topics.push_back({"camera/frame", false, 6000, 3, 0, 1, 0, 0});
  n.counters.emplace_back("frames_dropped", 4);
  r.nodes.push_back(n);
  // The monitor's reader of vision/features: 10 periods in writer-late gaps, one in a
  // reader-busy gap within the timer floor.
  m::MissLog log({"vision/features"}, 100'000);
  log.record(0, {1'000'000, 42'000'000, 10, 38'000'000, m::MissCause::kWriterLate});
  log.record(0, {60'000'000, 4'050'000, 1, 50'000, m::MissCause::kReaderBusy});
  r.misses = log.summary();
  // The tracker's 3 misses came before the monitor's first look: unexplained.
  r.readers = m::ReaderMissTable{}.update(r.misses, r.nodes);
  return r;
}

}  // namespace

TEST(Prometheus, EscapesAndSanitizes) {
  EXPECT_EQ(m::escape_label("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
  EXPECT_EQ(m::sanitize_metric_name("camera/frame-1"), "camera_frame_1");
  EXPECT_EQ(m::sanitize_metric_name("9x"), "_9x");
}

TEST(Prometheus, EveryLineIsACommentOrAWellFormedSample) {
  const std::string text = m::format_prometheus(sample_report());
  const std::regex sample_line(
      R"(^[a-zA-Z_:][a-zA-Z0-9_:]*(\{([a-zA-Z_][a-zA-Z0-9_]*="([^"\\\n]|\\.)*",?)*\})? [-+0-9.eE]+(NaN)?$)");
  std::istringstream in(text);
  std::string line;
  int samples = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# HELP ", 0) == 0 || line.rfind("# TYPE ", 0) == 0) continue;
    EXPECT_TRUE(std::regex_match(line, sample_line)) << line;
    ++samples;
  }
  EXPECT_GT(samples, 20);
  EXPECT_EQ(text.back(), '\n');
}

TEST(Prometheus, CarriesTheFiguresOfTheReport) {
  const std::string text = m::format_prometheus(sample_report());
  for (const char* expected : {
           "# TYPE tweezers_topic_deadline_missed_total counter\n",
           "tweezers_topic_deadline_missed_total{topic=\"vision/features\"} 12\n",
           "tweezers_topic_gap_missed_periods_total{topic=\"vision/features\"} 11\n",
           "tweezers_topic_rate_hz{topic=\"vision/features\"} 499.5\n",
           "tweezers_topic_deadline_seconds{topic=\"vision/features\"} 0.004\n",
           "tweezers_topic_alive_writers{topic=\"vision/features\"} 1\n",
           "# TYPE tweezers_stage_latency_seconds histogram\n",
           // Cumulative, with bounds from 10 us to 100 ms and +Inf.
           "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"1e-05\"} 0\n",
           "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"0.0002\"} 100\n",
           "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"0.0005\"} 900\n",
           "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"0.002\"} 1000\n",
           "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"+Inf\"} 1000\n",
           "tweezers_stage_latency_seconds_sum{stage=\"end_to_end\"} 0.64\n",
           "tweezers_stage_latency_seconds_count{stage=\"end_to_end\"} 1000\n",
           "# TYPE tweezers_node_loop_lateness_seconds histogram\n",
           "tweezers_node_loop_lateness_seconds_bucket{node=\"trac\\\"ker\",le=\"2e-05\"} 55\n",
           "tweezers_node_loop_lateness_seconds_bucket{node=\"trac\\\"ker\",le=\"0.01\"} 59\n",
           "tweezers_node_loop_lateness_seconds_bucket{node=\"trac\\\"ker\",le=\"+Inf\"} 60\n",
           "tweezers_node_loop_lateness_seconds_count{node=\"trac\\\"ker\"} 60\n",
           "# TYPE tweezers_deadline_misses_total counter\n",
           "tweezers_deadline_misses_total{topic=\"vision/features\",reader=\"monitor\","
           "cause=\"writer_late\"} 10\n",
           "tweezers_deadline_misses_total{topic=\"vision/features\",reader=\"monitor\","
           "cause=\"reader_busy\"} 1\n",
           "tweezers_deadline_misses_total{topic=\"vision/features\",reader=\"monitor\","
           "cause=\"delivery_late\"} 0\n",
           "tweezers_deadline_misses_total{topic=\"camera/frame\",reader=\"trac\\\"ker\","
           "cause=\"unexplained\"} 3\n",
           "tweezers_deadline_miss_events_total{topic=\"vision/features\",cause=\"writer_late\"} "
           "1\n",
           "tweezers_deadline_miss_events_within_timer_floor_total{topic=\"vision/features\"} 1\n",
           "tweezers_monitor_timer_floor_seconds 0.0001\n",
           "tweezers_node_loop_overruns_total{node=\"trac\\\"ker\"} 2\n",
           "tweezers_node_topic_deadline_missed_total{node=\"trac\\\"ker\",topic=\"camera/frame\","
           "endpoint=\"reader\"} 3\n",
           "tweezers_node_events_total{node=\"trac\\\"ker\",name=\"frames_dropped\"} 4\n",
       }) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected;
  }
}

// The monitor's own diagnostics repeat its readers' counts: one series per topic and
// reader all the same (Prometheus refuses a duplicate series).
TEST(Prometheus, EachMissSeriesAppearsOnce) {
  m::Report r = sample_report();
  m::NodeReport self;
  self.node = "monitor";
  self.topics.push_back({"vision/features", false, 6000, 12, 0, 1, 0, 0});
  r.nodes.push_back(self);
  r.readers = m::ReaderMissTable{}.update(r.misses, r.nodes);
  const std::string text = m::format_prometheus(r);
  const std::string series =
      "tweezers_deadline_misses_total{topic=\"vision/features\",reader=\"monitor\","
      "cause=\"writer_late\"}";
  const auto first = text.find(series);
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find(series, first + 1), std::string::npos) << text;
  EXPECT_EQ(r.readers.size(), 2u);
}

TEST(Prometheus, NoQuantileOrSummaryIsLeft) {
  const std::string text = m::format_prometheus(sample_report());
  EXPECT_EQ(text.find("quantile="), std::string::npos);
  EXPECT_EQ(text.find(" summary\n"), std::string::npos);
  // A node without a loop (no iterations) has no lateness histogram at all.
  m::Report r = sample_report();
  r.nodes[0].loop_iterations = 0;
  EXPECT_EQ(m::format_prometheus(r).find("tweezers_node_loop_lateness_seconds_bucket"),
            std::string::npos);
}

std::string run(const std::string& command, int& status) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  if (p == nullptr) {
    status = -1;
    return out;
  }
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  status = pclose(p);
  return out;
}

bool have_promtool() {
  return std::system("command -v promtool > /dev/null 2>&1") == 0;
}

// Prometheus's own linter and parser: exit 0 and no complaint.
TEST(Prometheus, PromtoolChecksTheTextClean) {
  if (!have_promtool()) {
    GTEST_SKIP() << "needs promtool (Debian package prometheus; scripts/setup.sh installs it)";
  }
  const auto path = std::filesystem::temp_directory_path() /
                    ("tweezers_metrics_" + std::to_string(getpid()) + ".prom");
  std::ofstream(path) << m::format_prometheus(sample_report());
  int status = -1;
  const std::string out = run("promtool check metrics < " + path.string(), status);
  std::filesystem::remove(path);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out, "") << out;
}

TEST(Prometheus, TheCellsScrapeConfigIsValid) {
  if (!have_promtool()) {
    GTEST_SKIP() << "needs promtool (Debian package prometheus; scripts/setup.sh installs it)";
  }
  int status = -1;
  const std::string out = run(
      "promtool check config " + tweezers::test::source_path("config/prometheus/prometheus.yml"),
      status);
  EXPECT_EQ(status, 0) << out;
}

// The Grafana dashboard imports as it is (a datasource variable, no fixed datasource) and
// queries only metrics the monitor exports.
TEST(Grafana, TheDashboardQueriesOnlyExportedMetrics) {
  std::ifstream in(tweezers::test::source_path("config/grafana/tweezers.json"));
  ASSERT_TRUE(in) << "config/grafana/tweezers.json";
  const auto dash = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(dash.is_discarded()) << "not JSON";
  EXPECT_EQ(dash["templating"]["list"][0]["type"], "datasource");
  const std::string text = m::format_prometheus(sample_report());
  const std::regex metric("tweezers_[a-z_]+");
  int queries = 0;
  for (const auto& panel : dash["panels"]) {
    if (panel["type"] == "row") continue;
    EXPECT_EQ(panel["datasource"]["uid"], "${datasource}") << panel["title"];
    for (const auto& target : panel["targets"]) {
      const std::string expr = target["expr"];
      ++queries;
      for (std::sregex_iterator it(expr.begin(), expr.end(), metric), end; it != end; ++it) {
        std::string line_start = "\n";  // appended: GCC 12 warns falsely on "\n" + string
        line_start += it->str();
        EXPECT_NE(text.find(line_start), std::string::npos)
            << it->str() << " in " << panel["title"];
      }
    }
  }
  EXPECT_GE(queries, 10);
}
