// tweezers-study on the real pipeline: a small study run whole, then as two shards
// merged, must give the unsharded report exactly; the same study run twice, the same
// metrics.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/test_env.hpp"

namespace fs = std::filesystem;
using tweezers::test::bin_path;
using tweezers::test::source_path;
using tweezers::test::test_domain;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class StudyPipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(bin_path("tweezers-study")) || !fs::exists(bin_path("tweezers-trials")))
      GTEST_SKIP() << "needs tweezers-study and tweezers-trials in TWEEZERS_BIN_DIR";
    dir_ = fs::temp_directory_path() / ("study_pipeline_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    study_ = (dir_ / "study.yaml").string();
    std::ofstream(study_) << "name: tiny\nscenarios: [plane_slide]\nseed: 4711\nvariants:\n"
                             "  - name: shipped\n  - name: eq10_off\n    set: {servo.plane.a: 0}\n";
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
    std::system("fastdds shm clean >/dev/null 2>&1");
  }
  int study(const std::string& args) {
    return run(bin_path("tweezers-study") + " " + args + " --domain " +
               std::to_string(test_domain()) + " --launch " +
               source_path("config/launch/sim.yaml") + " >/dev/null");
  }
  fs::path dir_;
  std::string study_;
};

}  // namespace

TEST_F(StudyPipeline, TwoShardsMergeIntoTheUnshardedReport) {
  const std::string common = "run " + study_ + " --trials 4";
  ASSERT_EQ(study(common + " --out " + (dir_ / "whole").string()), 0);
  ASSERT_EQ(study(common + " --shard 0/2 --out " + (dir_ / "s0").string()), 0);
  ASSERT_EQ(study(common + " --shard 1/2 --out " + (dir_ / "s1").string()), 0);
  ASSERT_EQ(study("merge " + (dir_ / "s1/report.json").string() + " " +
                  (dir_ / "s0/report.json").string() + " --out " + (dir_ / "merged").string()),
            0);
  // Lockstep is deterministic per seed and every trial's images depend on its seed
  // alone (not on the trials a pipeline ran before it), so the shards, which run the
  // trials in another order, give the same records to the last digit, and their merge
  // is the unsharded report byte for byte.
  const std::string whole = slurp(dir_ / "whole/report.json");
  const auto j = nlohmann::json::parse(whole);
  const auto m = nlohmann::json::parse(slurp(dir_ / "merged/report.json"));
  ASSERT_EQ(m["cells"].size(), j["cells"].size());
  for (std::size_t c = 0; c < j["cells"].size(); ++c) {
    ASSERT_EQ(m["cells"][c]["trials"].size(), j["cells"][c]["trials"].size());
    for (std::size_t i = 0; i < j["cells"][c]["trials"].size(); ++i) {
      EXPECT_EQ(m["cells"][c]["trials"][i].dump(), j["cells"][c]["trials"][i].dump())
          << "cell " << c << " trial " << i;
    }
  }
  EXPECT_EQ(slurp(dir_ / "merged/report.json"), whole);
  ASSERT_EQ(j["cells"].size(), 2u);
  for (const auto& c : j["cells"]) {
    ASSERT_EQ(c["trials"].size(), 4u);
    // Every trial had a trace: the contact metrics are defined for each.
    EXPECT_EQ(c["metrics"]["slip_events"]["count"].get<int>(), 4) << c.dump();
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(c["trials"][i]["index"].get<std::size_t>(), i);
      // Paired: both variants ran the same seeds.
      EXPECT_EQ(c["trials"][i]["seed"], j["cells"][0]["trials"][i]["seed"]);
    }
  }
  EXPECT_TRUE(j["cells"][1].contains("vs_baseline"));
}

// The same study and seed run twice, each on a fresh pipeline: the reports, trace
// metrics included, are identical to the last digit.
TEST_F(StudyPipeline, SameSeedTwiceGivesIdenticalMetrics) {
  std::ofstream(study_) << "name: rerun\nscenarios: [plane_slide, upward]\nseed: 99\n"
                           "variants:\n  - name: shipped\n";
  const std::string common = "run " + study_ + " --trials 3";
  ASSERT_EQ(study(common + " --out " + (dir_ / "a").string()), 0);
  ASSERT_EQ(study(common + " --out " + (dir_ / "b").string()), 0);
  const auto a = nlohmann::json::parse(slurp(dir_ / "a/report.json"));
  const auto b = nlohmann::json::parse(slurp(dir_ / "b/report.json"));
  ASSERT_EQ(a["cells"].size(), 2u);
  ASSERT_EQ(b["cells"].size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(a["cells"][c]["metrics"].dump(), b["cells"][c]["metrics"].dump()) << "cell " << c;
    ASSERT_EQ(a["cells"][c]["trials"].size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(a["cells"][c]["trials"][i].dump(), b["cells"][c]["trials"][i].dump())
          << "cell " << c << " trial " << i;
    }
    // Metrics that a trace defines for every trial are there to compare.
    EXPECT_EQ(a["cells"][c]["metrics"]["slip_events"]["count"].get<int>(), 3);
  }
  EXPECT_EQ(slurp(dir_ / "a/report.json"), slurp(dir_ / "b/report.json"));
}

TEST_F(StudyPipeline, BadOverrideStopsBeforeAnyTrial) {
  std::ofstream(study_) << "name: bad\nscenarios: [upward]\nvariants:\n  - name: a\n"
                           "    set: {servo.plane.nope: 0}\n";
  EXPECT_EQ(study("run " + study_ + " --out " + (dir_ / "bad").string()), 2);
  EXPECT_FALSE(fs::exists(dir_ / "bad/runs"));
}
