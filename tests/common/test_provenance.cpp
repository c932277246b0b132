#include "common/provenance.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "common/log.hpp"

namespace tc = tweezers::common;

namespace {
const std::regex kIso8601(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3,6}Z)");
}

TEST(Provenance, Sha256MatchesTheStandardVectors) {
  EXPECT_EQ(tc::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(tc::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string path = ::testing::TempDir() + "provenance_abc.yaml";
  std::ofstream(path) << "abc";
  EXPECT_EQ(tc::sha256_file(path), tc::sha256_hex("abc"));
  EXPECT_THROW(tc::sha256_file("/nonexistent/x.yaml"), std::runtime_error);
}

TEST(Provenance, NamesTheBuildTheMachineTheRunAndTheConfigs) {
  const std::string path = ::testing::TempDir() + "provenance_cfg.yaml";
  std::ofstream(path) << "rate: 1000\n";
  const tc::Provenance p = tc::collect_provenance({path, "/nonexistent/missing.yaml"});
  const auto j = nlohmann::json::parse(tc::provenance_json(p));
  for (const char* key : {"commit", "host", "kernel", "cpu", "fastdds_version", "compiler",
                          "build_type", "started_at"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_FALSE(j[key].get<std::string>().empty()) << key;
  }
  EXPECT_TRUE(j["dirty"].is_boolean());
  EXPECT_TRUE(std::regex_match(j["started_at"].get<std::string>(), kIso8601)) << j.dump();
  ASSERT_FALSE(j["command_line"].empty());
  EXPECT_NE(j["command_line"][0].get<std::string>().find("test_common"), std::string::npos);
  EXPECT_EQ(j["config_sha256"][path], tc::sha256_hex("rate: 1000\n"));
  EXPECT_EQ(
      j["config_sha256"]["/nonexistent/missing.yaml"].get<std::string>().rfind("unreadable: ", 0),
      0u);
  EXPECT_NE(j["fastdds_version"].get<std::string>(), "unknown");
}

TEST(Provenance, Iso8601IsUtcWithMilliseconds) {
  using namespace std::chrono;
  const system_clock::time_point t(milliseconds(1'000'000'000'123LL));
  EXPECT_EQ(tc::iso8601_utc(t), "2001-09-09T01:46:40.123Z");
}

TEST(Log, LinesStartWithAnIso8601WallClockTime) {
  char buf[64];
  const int n = tc::format_log_time(buf, sizeof buf);
  ASSERT_EQ(n, 27);
  EXPECT_TRUE(std::regex_match(std::string(buf), kIso8601)) << buf;
  tc::Logger log("t", tc::LogLevel::kInfo);
  testing::internal::CaptureStderr();
  log.warn("hello %d", 7);
  const std::string line = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(
      std::regex_match(line, std::regex(R"(\d{4}-\d\d-\d\dT[0-9:.]+Z \[warn\] t: hello 7\n)")))
      << line;
}
