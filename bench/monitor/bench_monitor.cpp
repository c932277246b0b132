// The monitor's costs: per sample on a reader thread (histogram record, gap tracker,
// stage bookkeeping) and per report (summaries, JSON, Prometheus text).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench/provenance_main.hpp"
#include "services/monitor/deadline.hpp"
#include "services/monitor/histogram.hpp"
#include "services/monitor/prometheus.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stages.hpp"

namespace m = tweezers::monitor;

namespace {

std::vector<std::uint64_t> latencies(std::size_t n) {
  std::mt19937_64 rng(3);
  std::lognormal_distribution<double> dist(11.0, 0.8);
  std::vector<std::uint64_t> out(n);
  for (auto& v : out) v = static_cast<std::uint64_t>(dist(rng));
  return out;
}

void BM_HistogramRecord(benchmark::State& state) {
  const auto values = latencies(4096);
  m::LatencyHistogram h;
  std::size_t i = 0;
  for (auto _ : state) {
    h.record(values[i++ & 4095]);
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_HistogramRecord);

void BM_StagesPerTrace(benchmark::State& state) {
  m::StageLatencies st;
  m::GapTracker gaps(2'000'000);
  std::uint64_t t = 1'000'000'000;
  for (auto _ : state) {
    t += 1'000'000;
    const m::TraceStamps tr{t / 1000, t, t + 100'000, t + 400'000, t + 450'000, t + 650'000};
    gaps.on_sample(t);
    st.on_frame(tr);
    st.on_features(tr);
    st.on_command(tr);
    st.on_applied(tr);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_StagesPerTrace);

void BM_HistogramSummary(benchmark::State& state) {
  m::LatencyHistogram h;
  for (auto v : latencies(100000)) h.record(v);
  for (auto _ : state) benchmark::DoNotOptimize(m::summarize(h));
}
BENCHMARK(BM_HistogramSummary);

m::Report full_report() {
  m::MonitorConfig c;
  for (const auto& t : m::monitored_topics()) c.topics.push_back({t, 2'000'000});
  m::ReportBuilder b(c, 0);
  m::StageLatencies st;
  for (auto v : latencies(10000)) {
    const m::TraceStamps tr{1, 1000, 1000 + v, 1000 + 2 * v, 1000 + 3 * v, 1000 + 4 * v};
    st.on_frame(tr);
    st.on_features(tr);
    st.on_command(tr);
  }
  std::vector<m::TopicInput> in;
  for (const auto& t : m::monitored_topics()) in.push_back({t, {}, m::GapTracker(2'000'000)});
  std::vector<m::NodeReport> nodes(5);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].node = "node" + std::to_string(i);
    for (int k = 0; k < 6; ++k) nodes[i].topics.push_back({"camera/frame", k % 2 == 0});
    for (int k = 0; k < 8; ++k) nodes[i].counters.emplace_back("counter" + std::to_string(k), k);
  }
  return b.build(1'000'000'000, in, st, nodes, false);
}

void BM_BuildReport(benchmark::State& state) {
  m::MonitorConfig c;
  for (const auto& t : m::monitored_topics()) c.topics.push_back({t, 2'000'000});
  m::ReportBuilder b(c, 0);
  m::StageLatencies st;
  std::vector<m::TopicInput> in;
  for (const auto& t : m::monitored_topics()) in.push_back({t, {}, m::GapTracker(2'000'000)});
  std::uint64_t now = 0;
  for (auto _ : state) benchmark::DoNotOptimize(b.build(now += 1'000'000'000, in, st, {}, false));
}
BENCHMARK(BM_BuildReport);

void BM_ReportJson(benchmark::State& state) {
  const auto r = full_report();
  for (auto _ : state) benchmark::DoNotOptimize(m::to_json(r));
}
BENCHMARK(BM_ReportJson);

void BM_ReportPrometheus(benchmark::State& state) {
  const auto r = full_report();
  for (auto _ : state) benchmark::DoNotOptimize(m::format_prometheus(r));
}
BENCHMARK(BM_ReportPrometheus);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
