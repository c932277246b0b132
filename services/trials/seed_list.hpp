#pragma once
// An explicit list of trial seeds ("--seeds 17,4711,..."), so a caller that runs the same
// trials under several configurations, or a share of them per machine, gives every run
// exactly the seeds it wants instead of the ones derived from --seed.
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::trials {

// Parses comma-separated unsigned 64-bit decimals; throws common::CliError naming the
// bad entry (empty entries, signs, non-digits, overflow, an empty list).
std::vector<std::uint64_t> parse_seed_list(const std::string& text);

}  // namespace tweezers::trials
