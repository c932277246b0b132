#include <gtest/gtest.h>

#include "common/cli.hpp"

using tweezers::common::Cli;
using tweezers::common::CliError;

namespace {
Cli make() {
  Cli cli("prog", "test");
  cli.option("rate", "HZ", "rate", "500").flag("json", "json").multi("image", "FILE", "images");
  return cli;
}
}  // namespace

TEST(Cli, ParsesOptionsFlagsAndMulti) {
  Cli cli = make();
  const char* argv[] = {"prog", "--rate=1000", "--json", "--image", "a.png", "b.png", "pos"};
  cli.parse_or_throw(7, argv);
  EXPECT_EQ(cli.get_int("rate"), 1000);
  EXPECT_TRUE(cli.has("json"));
  EXPECT_EQ(cli.get_all("image"), (std::vector<std::string>{"a.png", "b.png", "pos"}));
}

TEST(Cli, DefaultsApply) {
  Cli cli = make();
  const char* argv[] = {"prog"};
  cli.parse_or_throw(1, argv);
  EXPECT_DOUBLE_EQ(cli.get_double("rate"), 500.0);
  EXPECT_FALSE(cli.has("json"));
}

TEST(Cli, RefusesUnknownOptionAndBadNumbers) {
  Cli cli = make();
  const char* bad[] = {"prog", "--rat", "5"};
  EXPECT_THROW(cli.parse_or_throw(3, bad), CliError);
  const char* nan[] = {"prog", "--rate", "fast"};
  cli.parse_or_throw(3, nan);
  EXPECT_THROW(cli.get_double("rate"), CliError);
  const char* missing[] = {"prog", "--rate"};
  EXPECT_THROW(cli.parse_or_throw(2, missing), CliError);
}

TEST(Cli, HelpReturnsZeroAndListsOptions) {
  Cli cli = make();
  const char* argv[] = {"prog", "--help"};
  testing::internal::CaptureStdout();
  const auto rc = cli.parse(2, argv);
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 0);
  EXPECT_NE(out.find("--rate HZ"), std::string::npos);
}
