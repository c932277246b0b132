#include "services/study/seeds.hpp"

#include <charconv>

#include "common/cli.hpp"

namespace tweezers::study {

// The same splitmix64 mix as services/trials (outcome_stats.cpp), so the seeds agree.
std::uint64_t trial_seed(std::uint64_t base, std::uint64_t scenario_index, std::uint64_t index) {
  std::uint64_t x =
      base ^ (scenario_index * 0x9E3779B97F4A7C15ULL) ^ (index * 0xD1B54A32D192ED03ULL);
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  const auto parse = [&](const std::string& part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  if (slash == std::string::npos || !parse(text.substr(0, slash), s.index) ||
      !parse(text.substr(slash + 1), s.count) || s.count < 1 || s.count > 10000 || s.index < 0 ||
      s.index >= s.count) {
    throw common::CliError("--shard '" + text + "' must read I/N with 0 <= I < N <= 10000");
  }
  return s;
}

std::vector<std::size_t> shard_indexes(std::size_t trials, Shard shard) {
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < trials;
       i += static_cast<std::size_t>(shard.count))
    out.push_back(i);
  return out;
}

}  // namespace tweezers::study
