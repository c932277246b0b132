#include "services/trials/seed_list.hpp"

#include <charconv>

#include "common/cli.hpp"

namespace tweezers::trials {

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      throw common::CliError("--seeds: entry " + std::to_string(seeds.size() + 1) + " '" + item +
                             "' is not an unsigned 64-bit integer");
    }
    seeds.push_back(value);
    start = comma + 1;
  }
  return seeds;
}

}  // namespace tweezers::trials
