// The launcher's per-byte cost: splitting children's output into prefixed lines.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/provenance_main.hpp"
#include "services/launch/line_buffer.hpp"

namespace {

void BM_LineBufferFeed(benchmark::State& state) {
  // 64 KB chunks of 80-byte log lines, as a read() from a busy child returns them.
  std::string chunk;
  while (chunk.size() < 65536) chunk += std::string(79, 'x') + '\n';
  chunk.resize(65536);
  tweezers::launch::LineBuffer buffer;
  std::size_t lines = 0;
  for (auto _ : state) {
    buffer.feed(chunk, [&](std::string_view l) { lines += l.size() > 0 ? 1 : 0; });
  }
  benchmark::DoNotOptimize(lines);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 65536);
}
BENCHMARK(BM_LineBufferFeed);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
