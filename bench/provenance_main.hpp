#pragma once
// TWEEZERS_BENCHMARK_MAIN(): Google Benchmark's main, with the run's provenance
// (common/provenance.hpp: commit, dirty tree, host, kernel, CPU, Fast DDS, compiler,
// build type, command line, start time) in the report's context, so a figure taken from
// --benchmark_format=json or --benchmark_out says what produced it. Google Benchmark's
// context holds strings only: "provenance" is the object serialised as JSON.
#include <benchmark/benchmark.h>

#include "common/provenance.hpp"

#define TWEEZERS_BENCHMARK_MAIN()                                                             \
  int main(int argc, char** argv) {                                                           \
    benchmark::AddCustomContext("provenance", tweezers::common::provenance_json(              \
                                                  tweezers::common::collect_provenance({}))); \
    benchmark::Initialize(&argc, argv);                                                       \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;                         \
    benchmark::RunSpecifiedBenchmarks();                                                      \
    benchmark::Shutdown();                                                                    \
    return 0;                                                                                 \
  }                                                                                           \
  int main(int, char**)
