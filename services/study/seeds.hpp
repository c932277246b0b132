#pragma once
// Trial seeds and shards. Trial i of scenario s gets the seed tweezers-trials derives for
// it (scenario index in plane_slide, upward, downward), whatever the variant: every
// variant sees the same seeds, and the baseline cell reproduces a plain
// `tweezers-trials --scenario all --seed S`. Shard I of N takes the trials whose index
// is I modulo N, so shards are fixed by the index alone and never overlap.
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::study {

std::uint64_t trial_seed(std::uint64_t base, std::uint64_t scenario_index, std::uint64_t index);

struct Shard {
  int index = 0;
  int count = 1;
};
// "I/N" with 0 <= I < N <= 10000; throws common::CliError otherwise.
Shard parse_shard(const std::string& text);

std::vector<std::size_t> shard_indexes(std::size_t trials, Shard shard);

}  // namespace tweezers::study
