#include "services/study/study_report.hpp"

#include <gtest/gtest.h>

namespace ts = tweezers::study;

namespace {

ts::Study demo() {
  return ts::parse_study(
      "name: demo\nscenarios: [plane_slide, upward]\nvariants:\n  - name: base\n  - name: off\n"
      "    set: {servo.plane.a: 0}\n",
      "demo.yaml");
}

// Trial i of a cell: grasped unless i is a multiple of `fail_every`; metrics that vary.
ts::TrialResult trial(std::size_t i, int fail_every) {
  ts::TrialResult t;
  t.index = i;
  t.seed = 1000 + i;
  const bool ok = i % static_cast<std::size_t>(fail_every) != 0;
  t.outcome = ok ? "grasped" : "flipped";
  if (ok) t.time_to_grasp_ms = 100.0 + 1.0 / 3.0 * static_cast<double>(i);
  t.metrics.slip_events = static_cast<double>(i % 3);
  t.metrics.touchdown_error_px = 0.1 * static_cast<double>(i) + 1e-13;
  return t;
}

ts::StudyReport full(std::size_t n, ts::Shard shard = {0, 1}) {
  ts::StudyReport r = ts::empty_report(demo(), n, 4711, shard);
  for (const auto& v : {"base", "off"}) {
    for (const auto& s : {"plane_slide", "upward"}) {
      ts::Cell c{v, s, {}};
      for (auto i : ts::shard_indexes(n, shard))
        c.trials.push_back(trial(i, std::string(v) == "base" ? 5 : 2));
      r.cells.push_back(c);
    }
  }
  return r;
}

ts::StudyReport round_trip(const ts::StudyReport& r) {
  return ts::from_json(nlohmann::json::parse(ts::to_json(r).dump(1)), "shard.json");
}

}  // namespace

TEST(StudyReport, MergedShardsAreExactlyTheUnshardedReport) {
  const std::string unsharded = ts::to_json(full(11)).dump(1);
  for (int count : {1, 2, 4, 11, 13}) {
    std::vector<ts::StudyReport> shards;
    for (int i = count - 1; i >= 0; --i) shards.push_back(round_trip(full(11, {i, count})));
    EXPECT_EQ(ts::to_json(ts::merge_reports(shards)).dump(1), unsharded) << count << " shards";
  }
}

TEST(StudyReport, SummariesPairTheVariantWithTheBaseline) {
  const auto r = full(10);
  const auto base = ts::summarize_cell(r, r.cells[0]);
  EXPECT_EQ(base.grasped, 8u);  // 0 and 5 fail
  EXPECT_FALSE(base.paired);
  const auto off = ts::summarize_cell(r, r.cells[2]);
  EXPECT_EQ(off.grasped, 5u);  // the even ones fail
  ASSERT_TRUE(off.paired);
  EXPECT_DOUBLE_EQ(off.diff, -0.3);
  EXPECT_LT(off.diff_low, -0.3);
  EXPECT_GT(off.diff_high, -0.3);
  // Discordant: 4 baseline-only (2, 4, 6, 8), 1 variant-only (5): 2 (1 + 5) / 2^5.
  EXPECT_NEAR(off.mcnemar_p, 0.375, 1e-12);
  ASSERT_EQ(off.outcomes.size(), 1u);
  EXPECT_EQ(off.outcomes[0], (std::pair<std::string, std::size_t>{"flipped", 5}));
  const auto json = ts::to_json(r);
  EXPECT_NEAR(json["cells"][2]["vs_baseline"]["mcnemar_exact_p"].get<double>(), 0.375, 1e-12);
  EXPECT_EQ(json["cells"][2]["metrics"]["slip_events"]["count"].get<int>(), 10);
  EXPECT_TRUE(json["cells"][2]["trials"][0]["time_to_grasp_ms"].is_null());
  EXPECT_NE(ts::format_table(r).find("off"), std::string::npos);
}

TEST(StudyReport, MergeRefusesGapsDuplicatesAndOtherStudies) {
  const auto a = round_trip(full(6, {0, 2}));
  const auto b = round_trip(full(6, {1, 2}));
  EXPECT_THROW(ts::merge_reports({a}), std::runtime_error);
  EXPECT_THROW(ts::merge_reports({a, a}), std::runtime_error);
  auto other = b;
  other.seed = 1;
  EXPECT_THROW(ts::merge_reports({a, other}), std::runtime_error);
  auto holed = b;
  holed.cells[1].trials.pop_back();
  EXPECT_THROW(ts::merge_reports({a, holed}), std::runtime_error);
  EXPECT_THROW(ts::from_json(nlohmann::json::parse("{\"study\": 3}"), "x.json"),
               std::runtime_error);
}
