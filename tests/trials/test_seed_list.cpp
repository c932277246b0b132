#include "services/trials/seed_list.hpp"

#include <gtest/gtest.h>

#include "common/cli.hpp"

using tweezers::trials::parse_seed_list;

TEST(SeedList, ParsesUnsigned64BitSeedsInOrder) {
  EXPECT_EQ(parse_seed_list("7"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parse_seed_list("18446744073709551615,0,42"),
            (std::vector<std::uint64_t>{18446744073709551615ULL, 0, 42}));
}

TEST(SeedList, RefusesWhatIsNotASeedNamingTheEntry) {
  for (const char* bad : {"", ",", "1,,2", "1,", "-1", "+1", "1.5", "18446744073709551616", "x"})
    EXPECT_THROW(parse_seed_list(bad), tweezers::common::CliError) << bad;
  try {
    parse_seed_list("1,2,x3");
  } catch (const tweezers::common::CliError& e) {
    EXPECT_EQ(std::string(e.what()), "--seeds: entry 3 'x3' is not an unsigned 64-bit integer");
  }
}
