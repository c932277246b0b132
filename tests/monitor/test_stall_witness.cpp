// The machine's stalls: the witness's step on plain numbers, the lock-free log's overlap
// sums, a deadline miss flagged as the machine's only when a stall covers its lateness
// (and then left out of the cell's figure, still counted), and the real witness threads
// at SCHED_FIFO, or the reason they do not run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>

#include "services/monitor/miss_log.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stall_log.hpp"
#include "services/monitor/stall_witness.hpp"

namespace m = tweezers::monitor;

namespace {

constexpr std::uint64_t kUs = 1000;
constexpr std::uint64_t kMs = 1000 * kUs;
constexpr std::uint64_t kT0 = 1000 * kMs;

TEST(StallWitness, AStepLateByMoreThanTheThresholdIsAStallAndSkipsThePeriodsItCovered) {
  m::StallLog log;
  // On time, and late within the threshold: no stall, the next period.
  EXPECT_EQ(m::witness_step(kT0, kT0 + 20 * kUs, kMs, 500 * kUs, log), kT0 + kMs);
  EXPECT_EQ(m::witness_step(kT0, kT0 + 400 * kUs, kMs, 500 * kUs, log), kT0 + kMs);
  EXPECT_EQ(log.count(), 0u);
  // 3.2 ms late: a stall from the due time to the wake-up, and the next period after it.
  EXPECT_EQ(m::witness_step(kT0, kT0 + 3200 * kUs, kMs, 500 * kUs, log), kT0 + 4 * kMs);
  ASSERT_EQ(log.count(), 1u);
  EXPECT_EQ(log.longest_ns(), 3200 * kUs);
  EXPECT_EQ(log.stalled_within(kT0, kT0 + 10 * kMs), 3200 * kUs);
}

TEST(StallLog, SumsTheOverlapOfItsStallsWithAWindow) {
  m::StallLog log;
  log.add(kT0, kT0 + 2 * kMs);
  log.add(kT0 + 5 * kMs, kT0 + 6 * kMs);
  log.add(kT0 + 9 * kMs, kT0 + 9 * kMs);  // empty: ignored
  EXPECT_EQ(log.count(), 2u);
  EXPECT_EQ(log.stalled_within(kT0 + 1 * kMs, kT0 + 5500 * kUs), 1500 * kUs);
  EXPECT_EQ(log.stalled_within(kT0 + 2 * kMs, kT0 + 5 * kMs), 0u);  // between them
  EXPECT_EQ(log.stalled_within(kT0 - 3 * kMs, kT0 + 20 * kMs), 3 * kMs);
  EXPECT_EQ(log.stalled_within(kT0 + 20 * kMs, kT0 + 10 * kMs), 0u);  // an empty window
}

TEST(StallLog, KeepsTheLatestWhenFull) {
  m::StallLog log;
  for (std::uint64_t i = 0; i < m::StallLog::kCapacity + 10; ++i) {
    log.add(kT0 + i * 10 * kMs, kT0 + i * 10 * kMs + kMs);
  }
  EXPECT_EQ(log.stalled_within(kT0, kT0 + 5 * kMs), 0u);  // overwritten
  const std::uint64_t last = kT0 + (m::StallLog::kCapacity + 9) * 10 * kMs;
  EXPECT_EQ(log.stalled_within(last, last + kMs), kMs);
}

TEST(StallLogs, TakeTheMostAnyOneCpuWasStoppedAndNothingWhenNotRunning) {
  m::StallLogs logs;
  logs.per_cpu.push_back(std::make_unique<m::StallLog>());
  logs.per_cpu.push_back(std::make_unique<m::StallLog>());
  logs.per_cpu[0]->add(kT0, kT0 + 1 * kMs);
  logs.per_cpu[1]->add(kT0, kT0 + 4 * kMs);
  EXPECT_EQ(logs.stalled_within(kT0, kT0 + 10 * kMs), 0u);  // not running
  logs.running = true;
  EXPECT_EQ(logs.stalled_within(kT0, kT0 + 10 * kMs), 4 * kMs);
  EXPECT_EQ(logs.stalls(), 2u);
  EXPECT_EQ(logs.longest_ns(), 4 * kMs);
}

// A 6 ms deadline; gaps from kT0 (the previous take).
m::GapMiss gap_from(std::uint64_t previous_take, std::uint64_t excess) {
  constexpr std::uint64_t kDeadline = 6 * kMs;
  return {previous_take + kDeadline, kDeadline + excess, 1, excess, m::MissCause::kWriterLate};
}

TEST(MissLog, FlagsAMissAsTheMachinesOnlyWhenAStallCoversItsLateness) {
  m::StallLogs stalls;
  stalls.per_cpu.push_back(std::make_unique<m::StallLog>());
  stalls.running = true;
  stalls.per_cpu[0]->add(kT0 + 3 * kMs, kT0 + 13 * kMs);     // 10 ms stopped
  stalls.per_cpu[0]->add(kT0 + 103 * kMs, kT0 + 104 * kMs);  // 1 ms
  m::MissLog log({"hand/joint_state"}, 100 * kUs, 8, &stalls);
  log.record(0, gap_from(kT0, 7 * kMs));              // 7 ms late, 10 ms stall in the gap
  log.record(0, gap_from(kT0 + 100 * kMs, 5 * kMs));  // 5 ms late, only 1 ms stalled
  log.record(0, gap_from(kT0 + 200 * kMs, 2 * kMs));  // no stall at all
  const m::MissSummary s = log.summary();
  ASSERT_EQ(s.recent.size(), 3u);
  EXPECT_TRUE(s.recent[0].machine_stall);
  EXPECT_DOUBLE_EQ(s.recent[0].stalled_us, 10'000.0);
  EXPECT_FALSE(s.recent[1].machine_stall);
  EXPECT_DOUBLE_EQ(s.recent[1].stalled_us, 1000.0);
  EXPECT_FALSE(s.recent[2].machine_stall);
  EXPECT_EQ(s.topics[0].machine_stall, 1u);
  // Every miss still counts; the cell's figure leaves out the machine's.
  EXPECT_EQ(s.events_total, 3u);
  EXPECT_EQ(m::misses_beyond_timer_floor(s), 3u);
  EXPECT_EQ(m::cell_misses(s), 2u);
  EXPECT_TRUE(s.stalls_watched);
  EXPECT_EQ(s.stalls, 2u);
}

TEST(MissLog, WithoutAWitnessNoMissIsTheMachines) {
  m::MissLog log({"hand/joint_state"}, 0);
  log.record(0, gap_from(kT0, 7 * kMs));
  const m::MissSummary s = log.summary();
  EXPECT_FALSE(s.recent[0].machine_stall);
  EXPECT_FALSE(s.stalls_watched);
  EXPECT_EQ(m::cell_misses(s), 1u);
}

TEST(StallWitness, RunsOneThreadPerCpuAtSchedFifoOrSaysWhyNot) {
  {
    const m::StallWitness off({.priority = 0});
    EXPECT_FALSE(off.running());
    EXPECT_NE(off.error().find("off"), std::string::npos);
  }
  const m::StallWitness w({.priority = 99});
  if (!w.running()) {
    EXPECT_NE(w.error().find("SCHED_FIFO"), std::string::npos) << w.error();
    if (::geteuid() != 0) GTEST_SKIP() << "not root: " << w.error();
    FAIL() << "root, and the witness does not run: " << w.error();
  }
  EXPECT_GE(w.cpus(), 1);
  EXPECT_TRUE(w.error().empty());
}

}  // namespace
