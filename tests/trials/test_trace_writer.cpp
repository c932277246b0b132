// The --trace CSV: a row per frame of ground truth, the tracker's and the servo's answers
// beside it by frame_seq, and empty cells where a frame got none.
#include "services/trials/trace_writer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace tweezers::trials {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::vector<std::string> lines(const TraceWriter& w) {
  std::stringstream out;
  w.write(out);
  std::vector<std::string> all;
  for (std::string l; std::getline(out, l);) all.push_back(l);
  return all;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

msgs::GroundTruth truth(std::uint64_t seq) {
  msgs::GroundTruth g;
  g.frame_seq(seq);
  g.sim_time(0.002 * static_cast<double>(seq));
  g.target_u(640.5);
  g.outcome(msgs::OUTCOME_RUNNING);
  return g;
}

TEST(TraceWriter, EveryRowHasTheHeadersColumns) {
  TraceWriter w;
  w.add_truth(truth(1));
  w.add_truth(truth(2));
  msgs::Features f;
  f.trace().frame_seq(2);
  f.target().valid(true);
  f.target().u(641.0);
  w.add_features(f);
  const auto all = lines(w);
  ASSERT_EQ(all.size(), 3U);
  const auto header = split(all[0]);
  EXPECT_EQ(header.front(), "frame_seq");
  EXPECT_EQ(header.back(), "outcome");
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(split(all[i]).size(), header.size()) << all[i];
  }
}

TEST(TraceWriter, AnswersGoBesideTheirFrameAndMissingOnesLeaveCellsEmpty) {
  TraceWriter w;
  w.add_truth(truth(7));
  w.add_truth(truth(8));
  msgs::Features f;
  f.trace().frame_seq(8);
  f.trace().frame_pub_ns(1'000'000);
  f.trace().features_pub_ns(1'250'000);
  f.target().valid(true);
  f.target().u(641.0);
  w.add_features(f);
  msgs::ServoStatus st;
  st.trace().frame_seq(8);
  st.gain(0.5);
  w.add_status(st);
  msgs::Trace a;
  a.frame_seq(8);
  a.exposure_ns(500'000);
  a.frame_pub_ns(1'000'000);
  a.features_pub_ns(1'250'000);
  a.command_pub_ns(1'400'000);
  a.applied_ns(1'500'000);
  w.add_applied(a);
  const auto all = lines(w);
  const auto header = split(all[0]);
  const auto r7 = split(all[1]);
  const auto r8 = split(all[2]);
  EXPECT_EQ(r7[column(header, "frame_seq")], "7");
  EXPECT_EQ(r7[column(header, "target_u")], "") << "frame 7 had no features";
  EXPECT_EQ(r7[column(header, "gain")], "");
  EXPECT_EQ(r7[column(header, "e2e_us")], "");
  EXPECT_EQ(r8[column(header, "true_target_u")], "640.5");
  EXPECT_EQ(r8[column(header, "target_u")], "641");
  EXPECT_EQ(r8[column(header, "gain")], "0.5");
  EXPECT_EQ(r8[column(header, "tracker_us")], "250");
  EXPECT_EQ(r8[column(header, "sim_us")], "500") << "exposure -> frame written";
  EXPECT_EQ(r8[column(header, "servo_us")], "150");
  EXPECT_EQ(r8[column(header, "command_us")], "100");
  EXPECT_EQ(r8[column(header, "e2e_us")], "1000");
}

TEST(TraceWriter, StampsOutOfOrderLeaveTheIntervalEmpty) {
  TraceWriter w;
  w.add_truth(truth(1));
  msgs::Trace a;
  a.frame_seq(1);
  a.exposure_ns(2'000'000);
  a.frame_pub_ns(1'000'000);  // before the exposure: no interval can be told
  a.features_pub_ns(2'100'000);
  a.command_pub_ns(2'200'000);
  a.applied_ns(2'300'000);
  w.add_applied(a);
  const auto all = lines(w);
  const auto header = split(all[0]);
  const auto r = split(all[1]);
  EXPECT_EQ(r[column(header, "sim_us")], "");
  EXPECT_EQ(r[column(header, "e2e_us")], "300");
}

TEST(TraceWriter, ClearForgetsTheTrialAndAFileThatCannotBeWrittenSaysSo) {
  TraceWriter w;
  w.add_truth(truth(1));
  test::TempDir dir("trace_writer");
  EXPECT_TRUE(w.write_file(dir.str() + "/trace.csv"));
  EXPECT_FALSE(w.write_file(dir.str() + "/no/such/dir/trace.csv"));
  EXPECT_EQ(w.rows(), 1U);
  w.clear();
  EXPECT_EQ(w.rows(), 0U);
  EXPECT_EQ(lines(w).size(), 1U) << "the header only";
}

}  // namespace
}  // namespace tweezers::trials
