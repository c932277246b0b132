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

TEST(Cli, RefusesAStrayArgumentWhenItTakesNoPositional) {
  Cli cli("prog", "test");
  cli.option("rate", "HZ", "rate", "500");
  const char* argv[] = {"prog", "--rate", "5", "upward"};
  try {
    cli.parse_or_throw(4, argv);
    FAIL() << "a stray argument was accepted";
  } catch (const CliError& e) {
    EXPECT_NE(std::string(e.what()).find("upward"), std::string::npos) << e.what();
  }
}

TEST(Cli, KeepsDeclaredPositionals) {
  Cli cli("prog", "test");
  cli.positional("FILE", "input").flag("json", "json");
  const char* argv[] = {"prog", "a.yaml", "--json"};
  cli.parse_or_throw(3, argv);
  EXPECT_EQ(cli.positionals(), (std::vector<std::string>{"a.yaml"}));
  EXPECT_TRUE(cli.has("json"));
}

TEST(Cli, KeepsSeveralPositionalsAroundOptions) {
  Cli cli("prog", "test");
  cli.positional("COMMAND", "run FILE").option("trials", "N", "trials");
  const char* argv[] = {"prog", "run", "--trials", "3", "a.yaml", "b.yaml"};
  cli.parse_or_throw(6, argv);
  EXPECT_EQ(cli.positionals(), (std::vector<std::string>{"run", "a.yaml", "b.yaml"}));
  EXPECT_EQ(cli.get_int("trials"), 3);
}

TEST(Cli, RefusesASingleOptionGivenTwice) {
  Cli cli = make();
  const char* argv[] = {"prog", "--rate", "1", "--rate", "2"};
  EXPECT_THROW(cli.parse_or_throw(5, argv), CliError);
}

TEST(Cli, TakesNegativeNumbersAsValues) {
  Cli cli("prog", "test");
  cli.option("seed", "N", "seed").option("q", "LIST", "values");
  const char* argv[] = {"prog", "--seed", "-3", "--q", "-0.5,1"};
  cli.parse_or_throw(5, argv);
  EXPECT_EQ(cli.get_int("seed"), -3);
  EXPECT_EQ(cli.get_doubles("q"), (std::vector<double>{-0.5, 1.0}));
}

TEST(Cli, SubcommandsHaveTheirOwnOptions) {
  Cli cli("prog", "test");
  cli.flag("realtime", "the node's");
  cli.command("render", "offline").option("seed", "N", "seed", "1");
  const char* ok[] = {"prog", "render", "--seed", "4"};
  cli.parse_or_throw(4, ok);
  EXPECT_EQ(cli.chosen_command(), "render");
  EXPECT_EQ(cli.subcommand("render").get_int("seed"), 4);
  EXPECT_FALSE(cli.has("realtime"));
  // A parent's option after the subcommand, a subcommand's before it, an unknown command.
  const char* mixed[] = {"prog", "render", "--realtime"};
  EXPECT_THROW(cli.parse_or_throw(3, mixed), CliError);
  const char* early[] = {"prog", "--seed", "4", "render"};
  EXPECT_THROW(cli.parse_or_throw(4, early), CliError);
  const char* unknown[] = {"prog", "dance"};
  EXPECT_THROW(cli.parse_or_throw(2, unknown), CliError);
  const char* none[] = {"prog", "--realtime"};
  cli.parse_or_throw(2, none);
  EXPECT_EQ(cli.chosen_command(), "");
  EXPECT_TRUE(cli.has("realtime"));
}

TEST(Cli, ShortHelpAndSubcommandHelp) {
  Cli cli("prog", "test");
  cli.command("render", "offline").option("seed", "N", "the seed of the render", "1");
  const char* argv[] = {"prog", "render", "-h"};
  testing::internal::CaptureStdout();
  const auto rc = cli.parse(3, argv);
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 0);
  EXPECT_NE(out.find("the seed of the render"), std::string::npos) << out;
}

TEST(Cli, HelpListsTheEnvironment) {
  Cli cli = make();
  cli.environment("TWEEZERS_DOMAIN", "domain when --domain is not given");
  const std::string text = cli.usage();
  EXPECT_NE(text.find("TWEEZERS_DOMAIN"), std::string::npos) << text;
  EXPECT_NE(text.find("TWEEZERS_CLOCK"), std::string::npos) << text;
  EXPECT_NE(text.find("--version"), std::string::npos) << text;
}

TEST(Cli, VersionNamesTheCommitAndFastDds) {
  Cli cli = make();
  const char* argv[] = {"prog", "--version"};
  testing::internal::CaptureStdout();
  const auto rc = cli.parse(2, argv);
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 0);
  EXPECT_EQ(out.rfind("prog ", 0), 0u) << out;
  EXPECT_NE(out.find("commit "), std::string::npos) << out;
  EXPECT_NE(out.find("Fast DDS 2."), std::string::npos) << out;
}
