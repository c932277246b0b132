// The nodes' latest diagnostics as the runner keeps them, and what a scenario added.
#include "services/trials/diagnostics_tally.hpp"

#include <gtest/gtest.h>

namespace tweezers::trials {
namespace {

TEST(DiagnosticsTally, ALaterReportReplacesTheNodesEarlierOne) {
  DiagnosticsTally t;
  t.set_counter("sim", "sim.frames_published", 100);
  t.set_counter("sim", "sim.frames_published", 250);
  EXPECT_EQ(t.counter_total("sim.frames_published"), 250U);
}

TEST(DiagnosticsTally, CounterTotalSumsTheNodesThatReportIt) {
  DiagnosticsTally t;
  t.set_counter("sim", "frames", 3);
  t.set_counter("sim2", "frames", 4);
  t.set_counter("tracker", "dropped_frames", 50);  // another counter ending in "frames"
  t.set_counter("servo", "frames_x", 60);
  EXPECT_EQ(t.counter_total("frames"), 7U);
  EXPECT_EQ(t.counter_total("absent"), 0U);
}

TEST(DiagnosticsTally, OnlyReadersMissDeadlines) {
  DiagnosticsTally t;
  t.set_topic_misses("servo", "r:vision/features", 5);
  t.set_topic_misses("tracker", "w:vision/features", 9);  // offered: the reader counts it
  EXPECT_EQ(t.misses_by_reader(), (NamedTotals{{"servo r:vision/features", 5}}));
  t.clear();
  EXPECT_TRUE(t.misses_by_reader().empty());
  EXPECT_TRUE(t.counters().empty());
}

TEST(DiagnosticsTally, MissesSinceCountsWhatEachReaderGained) {
  const NamedTotals before{{"servo r:vision/features", 5}, {"sim r:hand/joint_command", 2}};
  // A reader first seen since, one that gained, one that did not, one whose node restarted
  // (its total went down: it gained nothing that can be told).
  const NamedTotals now{{"servo r:vision/features", 8},
                        {"sim r:hand/joint_command", 2},
                        {"tracker r:camera/frame", 4}};
  const MissesDelta d = misses_since(before, now);
  EXPECT_EQ(d.total, 7U);
  EXPECT_EQ(d.by_reader,
            (NamedTotals{{"servo r:vision/features", 3}, {"tracker r:camera/frame", 4}}));
  EXPECT_EQ(misses_since(now, before).total, 0U);
}

}  // namespace
}  // namespace tweezers::trials
