// The monitor's statistics on plain data: histogram percentiles, stage latencies from
// traces, deadline/gap bookkeeping, rates, the report builder and the configuration.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "common/config.hpp"
#include "common/stats.hpp"
#include "services/monitor/config.hpp"
#include "services/monitor/deadline.hpp"
#include "services/monitor/histogram.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stages.hpp"

namespace m = tweezers::monitor;
using tweezers::common::ConfigError;
using tweezers::common::ConfigMap;

TEST(LatencyHistogram, BucketsAreContiguousAndTight) {
  std::size_t previous = 0;
  for (std::uint64_t v : {0ull, 1ull, 127ull, 128ull, 129ull, 255ull, 256ull, 1000ull, 123456ull,
                          987654321ull, ~0ull}) {
    const std::size_t b = m::LatencyHistogram::bucket_of(v);
    EXPECT_LT(b, m::LatencyHistogram::kBuckets) << v;
    EXPECT_LE(m::LatencyHistogram::bucket_lower(b), v) << v;
    EXPECT_GE(m::LatencyHistogram::bucket_upper(b), v) << v;
    // Relative width of a bucket is at most 1/64.
    const double width = static_cast<double>(m::LatencyHistogram::bucket_upper(b) -
                                             m::LatencyHistogram::bucket_lower(b));
    EXPECT_LE(width, static_cast<double>(v) / 64.0 + 1.0) << v;
    EXPECT_GE(b, previous);
    previous = b;
  }
  for (std::size_t b = 1; b < m::LatencyHistogram::kBuckets; ++b) {
    ASSERT_EQ(m::LatencyHistogram::bucket_lower(b), m::LatencyHistogram::bucket_upper(b - 1) + 1)
        << b;
  }
}

TEST(LatencyHistogram, PercentilesMatchExactOnesWithinResolution) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> dist(11.0, 0.8);  // ~60 us median, long tail
  m::LatencyHistogram h;
  std::vector<double> exact;
  for (int i = 0; i < 20000; ++i) {
    const auto v = static_cast<std::uint64_t>(dist(rng));
    h.record(v);
    exact.push_back(static_cast<double>(v));
  }
  const auto s = tweezers::common::summarize(exact);
  EXPECT_EQ(h.count(), 20000u);
  EXPECT_DOUBLE_EQ(static_cast<double>(h.max()), s.max);
  EXPECT_DOUBLE_EQ(static_cast<double>(h.min()), s.min);
  for (auto [q, want] : {std::pair{0.5, s.p50}, std::pair{0.99, s.p99}}) {
    const double got = static_cast<double>(h.percentile(q));
    EXPECT_GE(got, want) << q;  // the bucket's upper edge: never optimistic
    EXPECT_LE(got, want * (1.0 + 1.0 / 64.0) + 1.0) << q;
  }
  EXPECT_NEAR(h.mean(), s.mean, 1e-6 * s.mean);
}

TEST(LatencyHistogram, MergeClearAndEmpty) {
  m::LatencyHistogram a, b;
  EXPECT_EQ(a.percentile(0.5), 0u);
  EXPECT_EQ(a.min(), 0u);
  for (std::uint64_t v = 1; v <= 100; ++v) a.record(v);
  for (std::uint64_t v = 101; v <= 200; ++v) b.record(v);
  a.merge(b);
  EXPECT_EQ(a.count(), 200u);
  EXPECT_EQ(a.percentile(0.5), 100u);  // exact below 128
  EXPECT_EQ(a.percentile(1.0), 200u);  // clamped to the max seen
  EXPECT_EQ(a.min(), 1u);
  a.clear();
  EXPECT_EQ(a.count(), 0u);
  EXPECT_EQ(a.max(), 0u);
}

namespace {
m::TraceStamps trace(std::uint64_t seq, std::uint64_t exposure) {
  // 100 us to publish the frame, 300 us tracking, 50 us servo, 200 us to apply.
  return {seq,
          exposure,
          exposure + 100'000,
          exposure + 400'000,
          exposure + 450'000,
          exposure + 650'000};
}
}  // namespace

TEST(StageLatencies, EachStageFromItsTwoStamps) {
  m::StageLatencies st;
  for (std::uint64_t k = 1; k <= 10; ++k) {
    const auto t = trace(k, k * 2'000'000);
    st.on_frame(t);
    st.on_features(t);
    st.on_command(t);
    st.on_applied(t);
    st.on_applied(t);  // the state repeats the last applied trace at 1 kHz
  }
  const auto us = [&](m::Stage s) {
    return static_cast<double>(st.stage(s).total.percentile(0.5)) / 1e3;
  };
  EXPECT_NEAR(us(m::Stage::kExposureToFrame), 100.0, 100.0 / 64);
  EXPECT_NEAR(us(m::Stage::kFrameToFeatures), 300.0, 300.0 / 64);
  EXPECT_NEAR(us(m::Stage::kFeaturesToCommand), 50.0, 50.0 / 64);
  EXPECT_NEAR(us(m::Stage::kCommandToApplied), 200.0, 200.0 / 64);
  EXPECT_NEAR(us(m::Stage::kEndToEnd), 650.0, 650.0 / 64);
  EXPECT_EQ(st.stage(m::Stage::kEndToEnd).total.count(), 10u);  // repeats not counted
  st.clear_period();
  EXPECT_EQ(st.stage(m::Stage::kEndToEnd).period.count(), 0u);
  EXPECT_EQ(st.stage(m::Stage::kEndToEnd).total.count(), 10u);
}

TEST(StageLatencies, MissingOrBackwardStampsAreInvalidNotRecorded) {
  m::StageLatencies st;
  m::TraceStamps t = trace(1, 1'000'000);
  t.frame_pub_ns = 0;  // the frame stage never stamped
  st.on_frame(t);
  st.on_features(t);
  m::TraceStamps back = trace(2, 5'000'000);
  back.command_pub_ns = back.features_pub_ns - 1;  // another host's clock, no PTP
  st.on_command(back);
  EXPECT_EQ(st.stage(m::Stage::kExposureToFrame).invalid, 1u);
  EXPECT_EQ(st.stage(m::Stage::kFrameToFeatures).invalid, 1u);
  EXPECT_EQ(st.stage(m::Stage::kFeaturesToCommand).invalid, 1u);
  EXPECT_EQ(st.stage(m::Stage::kFeaturesToCommand).total.count(), 0u);
  m::TraceStamps none{};  // a state before any command was applied
  st.on_applied(none);
  EXPECT_EQ(st.stage(m::Stage::kEndToEnd).invalid, 0u);
  EXPECT_EQ(st.stage(m::Stage::kEndToEnd).total.count(), 0u);
  EXPECT_FALSE(m::stamp_delta(5, 4).has_value());
  EXPECT_EQ(*m::stamp_delta(4, 5), 1u);
}

TEST(Deadline, PeriodFromRateAndFactor) {
  EXPECT_EQ(m::deadline_period_ns(500.0, 2.0), 4'000'000u);
  EXPECT_EQ(m::deadline_period_ns(1000.0, 1.5), 1'500'000u);
  EXPECT_EQ(m::deadline_period_ns(0.0, 2.0), 0u);
  EXPECT_THROW(m::deadline_period_ns(500.0, 0.5), std::invalid_argument);
  EXPECT_THROW(m::deadline_period_ns(-1.0, 2.0), std::invalid_argument);
}

TEST(Deadline, GapTrackerCountsMissedPeriodsOfAPause) {
  m::GapTracker g(4'000'000);              // 4 ms
  EXPECT_EQ(g.missed(1'000'000'000), 0u);  // nothing published yet: not late
  std::uint64_t t = 1'000'000'000;
  for (int i = 0; i < 100; ++i, t += 2'000'000) g.on_sample(t);  // 500 Hz
  EXPECT_EQ(g.missed(t - 2'000'000), 0u);
  EXPECT_EQ(g.gaps(), 0u);
  const std::uint64_t last = t - 2'000'000;
  // A 50 ms pause, still going on: counted as it goes.
  EXPECT_EQ(g.missed(last + 30'000'000), 7u);
  g.on_sample(last + 50'000'000);
  EXPECT_EQ(g.missed(last + 50'000'000), 12u);  // floor(50 / 4)
  EXPECT_EQ(g.gaps(), 1u);
  EXPECT_EQ(g.max_gap_ns(last + 50'000'000), 50'000'000u);
  m::GapTracker none(0);
  none.on_sample(1);
  EXPECT_EQ(none.missed(1'000'000'000), 0u);
}

TEST(Deadline, Rate) {
  EXPECT_DOUBLE_EQ(m::rate_hz(100, 600, 0, 1'000'000'000), 500.0);
  EXPECT_DOUBLE_EQ(m::rate_hz(100, 600, 5, 5), 0.0);
  EXPECT_DOUBLE_EQ(m::rate_hz(600, 100, 0, 1'000'000'000), 0.0);
}

namespace {
const char* kConfig = R"(camera_rate_hz: 500
state_rate_hz: 1000
deadline_factor: 2
report_period_s: 0.5
outputs:
  json_out: /tmp/x.jsonl
  metrics_port: 9464
  live: off
)";
std::string config_error(const std::string& text) {
  try {
    m::MonitorConfig::parse(ConfigMap::load_string(text, "monitor.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(MonitorConfig, ParsesAndTakesDeadlinesPerTopic) {
  auto c = m::MonitorConfig::parse(ConfigMap::load_string(kConfig, "monitor.yaml"));
  EXPECT_DOUBLE_EQ(c.camera_rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(c.deadline_factor, 2.0);
  EXPECT_DOUBLE_EQ(c.report_period_s, 0.5);
  EXPECT_EQ(c.metrics_port, 9464);
  EXPECT_EQ(c.json_out, "/tmp/x.jsonl");
  EXPECT_EQ(c.live, m::LiveMode::kOff);
  EXPECT_EQ(c.topics.size(), m::monitored_topics().size());
  EXPECT_EQ(c.find("camera/frame")->deadline_ns, 0u);  // until the node sets them
  c.set_deadline("camera/frame", m::deadline_period_ns(c.camera_rate_hz, c.deadline_factor));
  EXPECT_EQ(c.find("camera/frame")->deadline_ns, 4'000'000u);
  EXPECT_THROW(c.set_deadline("camera/frames", 1), std::invalid_argument);
  EXPECT_EQ(c.find("nope"), nullptr);
  // 0 Hz is allowed: no deadlines (lockstep).
  EXPECT_DOUBLE_EQ(m::MonitorConfig::parse(ConfigMap::load_string("camera_rate_hz: 0\n", "m.yaml"))
                       .camera_rate_hz,
                   0.0);
}

TEST(MonitorConfig, BadFilesNameFileLineAndKey) {
  EXPECT_NE(config_error("state_rate_hz: 10\n").find("key 'camera_rate_hz': required"),
            std::string::npos);
  EXPECT_NE(config_error("camera_rate_hz: 500\ndeadline_factor: 0.5\n")
                .find("monitor.yaml:2: key 'deadline_factor'"),
            std::string::npos);
  EXPECT_NE(config_error("camera_rate_hz: -5\n").find("monitor.yaml:1: key 'camera_rate_hz'"),
            std::string::npos);
  EXPECT_NE(config_error("camera_rate_hz: 500\noutputs:\n  live: sometimes\n")
                .find("monitor.yaml:3: key 'outputs.live'"),
            std::string::npos);
  EXPECT_NE(config_error("camera_rate_hz: 500\noutputs:\n  metrics_prt: 1\n")
                .find("monitor.yaml:3: key 'outputs.metrics_prt': unknown key"),
            std::string::npos);
}

TEST(MonitorConfig, TheStallWitnessDefaultsOnAndIsBounded) {
  const auto d = m::MonitorConfig::parse(ConfigMap::load_string("camera_rate_hz: 500\n", "m.yaml"));
  EXPECT_EQ(d.stall_witness_priority, 99);
  EXPECT_DOUBLE_EQ(d.stall_period_ms, 2.0);
  EXPECT_DOUBLE_EQ(d.stall_threshold_us, 500.0);
  const auto off = m::MonitorConfig::parse(ConfigMap::load_string(
      "camera_rate_hz: 500\nstall_witness:\n  priority: 0\n  period_ms: 5\n", "m.yaml"));
  EXPECT_EQ(off.stall_witness_priority, 0);
  EXPECT_DOUBLE_EQ(off.stall_period_ms, 5.0);
  EXPECT_NE(config_error("camera_rate_hz: 500\nstall_witness:\n  priority: 120\n")
                .find("monitor.yaml:3: key 'stall_witness.priority'"),
            std::string::npos);
  EXPECT_NE(config_error("camera_rate_hz: 500\nstall_witness:\n  threshold: 5\n")
                .find("key 'stall_witness.threshold': unknown key"),
            std::string::npos);
}

TEST(ReportBuilder, PeriodFiguresFromRunningCounters) {
  auto c = m::MonitorConfig::parse(ConfigMap::load_string(kConfig, "monitor.yaml"));
  c.set_deadline("vision/features", 4'000'000);
  m::ReportBuilder builder(c, 0);
  m::StageLatencies stages;
  m::TopicInput features{"vision/features", {}, m::GapTracker(4'000'000)};
  std::uint64_t t = 0;
  for (int i = 0; i < 500; ++i, t += 2'000'000) features.gaps.on_sample(t);
  features.counters.samples = 500;
  features.counters.alive_writers = 1;
  features.counters.deadline_missed = 3;
  auto r1 = builder.build(1'000'000'000, {features}, stages, {}, false);
  ASSERT_EQ(r1.topics.size(), 1u);
  EXPECT_DOUBLE_EQ(r1.topics[0].rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(r1.topics[0].deadline_ms, 4.0);
  EXPECT_EQ(r1.topics[0].deadline_missed_period, 3u);
  EXPECT_EQ(r1.topics[0].gap_missed, 0u);
  features.counters.samples = 750;  // 250 in the next half second
  features.counters.deadline_missed = 10;
  m::NodeReport node;
  node.node = "tracker";
  node.received_ns = 1'200'000'000;
  auto r2 = builder.build(1'500'000'000, {features}, stages, {node}, true);
  EXPECT_DOUBLE_EQ(r2.topics[0].rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(r2.topics[0].mean_rate_hz, 500.0);
  EXPECT_EQ(r2.topics[0].samples_period, 250u);
  EXPECT_EQ(r2.topics[0].deadline_missed_period, 7u);
  EXPECT_EQ(r2.topics[0].total.deadline_missed, 10u);
  // 502 ms since the last sample with the writer alive: 125 periods of 4 ms missed.
  EXPECT_EQ(r2.topics[0].gap_missed, 125u);
  EXPECT_NEAR(r2.topics[0].max_gap_ms, 502.0, 1e-9);
  // Once the writer has gone, the silence is not a run of deadline misses.
  features.counters.alive_writers = 0;
  const auto r3 = builder.build(3'000'000'000, {features}, stages, {}, false);
  EXPECT_EQ(r3.topics[0].gap_missed, 0u);
  EXPECT_NEAR(r3.topics[0].max_gap_ms, 2.0, 1e-9);
  ASSERT_EQ(r2.nodes.size(), 1u);
  EXPECT_NEAR(r2.nodes[0].age_s, 0.3, 1e-9);
  EXPECT_TRUE(r2.final);
  EXPECT_EQ(r2.stages.size(), m::kStageCount);
  const std::string json = m::to_json(r2);
  EXPECT_NE(json.find("\"topic\":\"vision/features\""), std::string::npos);
  EXPECT_NE(json.find("\"deadline_missed\":10"), std::string::npos);
  EXPECT_NE(json.find("\"stage\":\"end_to_end\""), std::string::npos);
  EXPECT_EQ(json.find('\n'), std::string::npos);  // one line
  const std::string table = m::format_table(r2);
  EXPECT_NE(table.find("vision/features"), std::string::npos);
  EXPECT_NE(table.find("tracker"), std::string::npos);
}

TEST(ReportBuilder, SplitsEndpointNames) {
  auto r = m::split_endpoint("r:camera/frame");
  EXPECT_EQ(r.topic, "camera/frame");
  EXPECT_FALSE(r.is_writer);
  auto w = m::split_endpoint("w:vision/features");
  EXPECT_EQ(w.topic, "vision/features");
  EXPECT_TRUE(w.is_writer);
  EXPECT_EQ(m::split_endpoint("x").topic, "x");
}
