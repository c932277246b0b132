// The cause of a deadline miss from plain stamps (miss_cause.hpp), the miss log's trial
// times and counts (miss_log.hpp), and the per-reader table that matches a node's counts
// against the writer's lateness the monitor saw (reader_misses.hpp).
#include <gtest/gtest.h>

#include <memory>

#include "services/monitor/miss_cause.hpp"
#include "services/monitor/miss_log.hpp"
#include "services/monitor/reader_misses.hpp"
#include "services/monitor/report.hpp"

namespace m = tweezers::monitor;
using m::MissCause;
using m::SampleStamps;

namespace {

constexpr std::uint64_t kUs = 1000;
constexpr std::uint64_t kMs = 1000 * kUs;
constexpr std::uint64_t kDeadline = 6 * kMs;  // three 2 ms periods
constexpr std::uint64_t kT0 = 1000 * kMs;

// A sample written at w, received d later, taken b after that, done c after the take.
SampleStamps sample(std::uint64_t w, std::uint64_t d, std::uint64_t b, std::uint64_t c = 10 * kUs) {
  return {w, w + d, w + d + b, w + d + b + c};
}

MissCause cause_of(const SampleStamps& a, const SampleStamps& b) {
  const auto miss = m::attribute_gap(a, b, kDeadline);
  EXPECT_TRUE(miss.has_value());
  return miss ? miss->cause : MissCause::kUnexplained;
}

}  // namespace

TEST(MissCause, NoMissWithinTheDeadlineOrWithoutOne) {
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  const SampleStamps b = sample(kT0 + 2 * kMs, 50 * kUs, 5 * kUs);
  EXPECT_FALSE(m::attribute_gap(a, b, kDeadline));
  EXPECT_FALSE(m::attribute_gap(a, sample(kT0 + 9 * kMs, 50 * kUs, 5 * kUs), 0));
  EXPECT_FALSE(m::attribute_gap(SampleStamps{}, b, kDeadline));  // no sample before
  EXPECT_FALSE(m::attribute_gap(b, a, kDeadline));               // not after the first
}

TEST(MissCause, WriterLateWhenTheNextSampleWasNotWrittenInTime) {
  // The writer stalled 10 ms (a trial's reset in the sim); delivery as usual.
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  const SampleStamps b = sample(kT0 + 10 * kMs, 50 * kUs, 5 * kUs);
  const auto miss = m::attribute_gap(a, b, kDeadline);
  ASSERT_TRUE(miss);
  EXPECT_EQ(miss->cause, MissCause::kWriterLate);
  EXPECT_EQ(miss->gap_ns, 10 * kMs);
  EXPECT_EQ(miss->periods, 1u);
  EXPECT_EQ(miss->excess_ns, 4 * kMs);
  EXPECT_EQ(miss->expired_ns, a.taken_ns + kDeadline);
}

TEST(MissCause, DeliveryLateWhenWrittenInTimeButReceivedAfterTheDeadline) {
  // Written 2 ms later, as due, but it took 7 ms to reach the reader's history.
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  const SampleStamps b = sample(kT0 + 2 * kMs, 7 * kMs, 5 * kUs);
  EXPECT_EQ(cause_of(a, b), MissCause::kDeliveryLate);
}

TEST(MissCause, ReaderBusyWhenReceivedInTimeButTakenLate) {
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  const SampleStamps b = sample(kT0 + 2 * kMs, 50 * kUs, 7 * kMs);  // queued 7 ms
  EXPECT_EQ(cause_of(a, b), MissCause::kReaderBusy);
}

TEST(MissCause, ReaderBusyWhenStillOnThePreviousSampleAsTheDeadlineRanOut) {
  // The previous sample held the reader's delivery thread for 8 ms: the next one, written
  // in time, could be received only after it (so its reception is late too).
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs, 8 * kMs);
  const SampleStamps b = {kT0 + 2 * kMs, a.done_ns + 5 * kUs, a.done_ns + 10 * kUs,
                          a.done_ns + 20 * kUs};
  EXPECT_EQ(cause_of(a, b), MissCause::kReaderBusy);
}

TEST(MissCause, TheWriterFirstWhenTheReaderWasBusyToo) {
  // The next sample did not exist when the deadline ran out: the writer was late,
  // whatever the reader was doing.
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs, 8 * kMs);
  const SampleStamps b = sample(kT0 + 12 * kMs, 50 * kUs, 5 * kUs);
  EXPECT_EQ(cause_of(a, b), MissCause::kWriterLate);
}

TEST(MissCause, UnexplainedWhenStampsAreMissingOrOutOfOrder) {
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  SampleStamps unstamped = sample(kT0 + 2 * kMs, 7 * kMs, 5 * kUs);
  unstamped.written_ns = 0;
  EXPECT_EQ(cause_of(a, unstamped), MissCause::kUnexplained);
  SampleStamps no_reception = sample(kT0 + 2 * kMs, 7 * kMs, 5 * kUs);
  no_reception.received_ns = 0;
  EXPECT_EQ(cause_of(a, no_reception), MissCause::kUnexplained);
  // Written after it was taken: the writer's clock is not the reader's (two hosts off PTP).
  SampleStamps skewed = sample(kT0 + 2 * kMs, 7 * kMs, 5 * kUs);
  skewed.written_ns = skewed.taken_ns + kMs;
  EXPECT_EQ(cause_of(a, skewed), MissCause::kUnexplained);
  // Received well before it was written.
  SampleStamps early = sample(kT0 + 2 * kMs, 7 * kMs, 5 * kUs);
  early.received_ns = early.written_ns - kMs;
  EXPECT_EQ(cause_of(a, early), MissCause::kUnexplained);
  // A few microseconds before: the wall-clock reception stamp's mapping, not a clock
  // problem; received at once, taken late.
  SampleStamps mapped = sample(kT0 + 2 * kMs, 0, 7 * kMs);
  mapped.received_ns = mapped.written_ns - 10 * kUs;
  EXPECT_EQ(cause_of(a, mapped), MissCause::kReaderBusy);
}

TEST(MissCause, PeriodsCountWholeDeadlinesInTheGap) {
  const SampleStamps a = sample(kT0, 50 * kUs, 5 * kUs);
  const auto miss = m::attribute_gap(a, sample(kT0 + 25 * kMs, 50 * kUs, 5 * kUs), kDeadline);
  ASSERT_TRUE(miss);
  EXPECT_EQ(miss->periods, 4u);  // 25 ms / 6 ms, as the arrival-gap count has it
}

TEST(MissCause, NamesAreThePrometheusLabels) {
  EXPECT_STREQ(m::miss_cause_name(MissCause::kWriterLate), "writer_late");
  EXPECT_STREQ(m::miss_cause_name(MissCause::kDeliveryLate), "delivery_late");
  EXPECT_STREQ(m::miss_cause_name(MissCause::kReaderBusy), "reader_busy");
  EXPECT_STREQ(m::miss_cause_name(MissCause::kDeliveryOrReader), "delivery_or_reader");
  EXPECT_STREQ(m::miss_cause_name(MissCause::kUnexplained), "unexplained");
}

namespace {

m::GapMiss miss_at(std::uint64_t expired, MissCause cause, std::uint64_t excess = kMs) {
  return {expired, kDeadline + excess, 1, excess, cause};
}

}  // namespace

TEST(MissLog, PutsEachMissInItsTrialsTime) {
  m::MissLog log({"camera/frame", "hand/joint_state"}, 100 * kUs, 4);
  log.record(1, miss_at(kT0, MissCause::kWriterLate));  // before any trial
  log.on_trial(7, true, kT0 + 10 * kMs);
  log.record(1, miss_at(kT0 + 12 * kMs, MissCause::kWriterLate));
  log.on_trial(7, false, kT0 + 500 * kMs);  // its outcome
  log.record(0, miss_at(kT0 + 503 * kMs, MissCause::kReaderBusy, 50 * kUs));
  const m::MissSummary s = log.summary();
  ASSERT_EQ(s.recent.size(), 3u);
  EXPECT_EQ(s.recent[0].since_start_ms, -1.0);
  EXPECT_FALSE(s.recent[0].in_trial);
  EXPECT_TRUE(s.recent[1].in_trial);
  EXPECT_EQ(s.recent[1].trial_id, 7u);
  EXPECT_DOUBLE_EQ(s.recent[1].since_start_ms, 2.0);
  EXPECT_EQ(s.recent[1].since_stop_ms, -1.0);
  EXPECT_FALSE(s.recent[2].in_trial);
  EXPECT_DOUBLE_EQ(s.recent[2].since_stop_ms, 3.0);
  EXPECT_TRUE(s.recent[2].within_timer_floor);  // 50 us late, the floor is 100 us
  EXPECT_EQ(s.topics[1].events[static_cast<std::size_t>(MissCause::kWriterLate)], 2u);
  EXPECT_EQ(s.topics[1].in_trial, 1u);
  EXPECT_EQ(s.topics[0].within_timer_floor, 1u);
  // Every miss is counted, those within the floor too; the figure of real lateness
  // leaves out only the latter.
  EXPECT_EQ(s.events_total, 3u);
  EXPECT_EQ(m::misses_beyond_timer_floor(s), 2u);
}

TEST(MissLog, KeepsTheLatestAndCountsThemAll) {
  m::MissLog log({"camera/frame"}, 0, 2);
  for (int i = 0; i < 5; ++i) {
    log.record(0, miss_at(kT0 + static_cast<std::uint64_t>(i) * kMs, MissCause::kDeliveryLate,
                          (i == 1 ? 9 : 1) * kMs));
  }
  log.record(9, miss_at(kT0, MissCause::kDeliveryLate));  // not a logged topic: ignored
  const m::MissSummary s = log.summary();
  EXPECT_EQ(s.events_total, 5u);
  ASSERT_EQ(s.recent.size(), 2u);
  EXPECT_EQ(s.recent[0].expired_ns, kT0 + 3 * kMs);
  EXPECT_EQ(s.recent[1].expired_ns, kT0 + 4 * kMs);
  // The longest stays after it has left the recent ones.
  EXPECT_EQ(s.topics[0].longest.expired_ns, kT0 + kMs);
  EXPECT_DOUBLE_EQ(s.topics[0].longest.gap_ms, 15.0);
  EXPECT_EQ(log.index_of("camera/frame"), 0u);
  EXPECT_EQ(log.index_of("nope"), 1u);
}

namespace {

m::NodeReport servo_with(std::uint64_t missed) {
  m::NodeReport n;
  n.node = "servo";
  m::NodeTopicHealth t;
  t.topic = "hand/joint_state";
  t.deadline_missed = missed;
  n.topics.push_back(t);
  m::NodeTopicHealth w;  // a writer's offered-deadline count is not a reader's miss
  w.topic = "hand/joint_command";
  w.is_writer = true;
  w.deadline_missed = 5;
  n.topics.push_back(w);
  return n;
}

std::uint64_t cause_count(const m::ReaderMisses& r, MissCause c) {
  return r.by_cause[static_cast<std::size_t>(c)];
}

}  // namespace

TEST(ReaderMissTable, MatchesANodesMissesAgainstTheWriterLatenessTheMonitorSaw) {
  m::MissLog log({"hand/joint_state"}, 0);
  m::ReaderMissTable table;
  // First look: the servo's 2 misses from before the monitor watched are not explained.
  auto rows = table.update(log.summary(), {servo_with(2)});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].reader, "monitor");
  EXPECT_EQ(rows[1].reader, "servo");
  EXPECT_EQ(cause_count(rows[1], MissCause::kUnexplained), 2u);
  // The writer stalls: the monitor sees one writer-late period, the servo counts 3
  // misses, one of them in the next period (its diagnostics came late).
  log.record(0, miss_at(kT0, MissCause::kWriterLate));
  log.record(0, miss_at(kT0 + 20 * kMs, MissCause::kWriterLate));
  rows = table.update(log.summary(), {servo_with(3)});
  EXPECT_EQ(cause_count(rows[0], MissCause::kWriterLate), 2u);
  EXPECT_EQ(rows[0].missed, 2u);
  EXPECT_EQ(cause_count(rows[1], MissCause::kWriterLate), 1u);
  rows = table.update(log.summary(), {servo_with(4)});
  EXPECT_EQ(cause_count(rows[1], MissCause::kWriterLate), 2u);
  EXPECT_EQ(cause_count(rows[1], MissCause::kDeliveryOrReader), 0u);
  // A miss the monitor saw no writer lateness for: the delivery to the servo or the servo.
  rows = table.update(log.summary(), {servo_with(5)});
  EXPECT_EQ(cause_count(rows[1], MissCause::kDeliveryOrReader), 1u);
  EXPECT_EQ(rows[1].missed, 5u);
  // A restarted servo counts from 0 again.
  rows = table.update(log.summary(), {servo_with(1)});
  EXPECT_EQ(rows[1].missed, 6u);
  EXPECT_EQ(rows[1].machine_stall, 0u);  // no stall witness: none is the machine's
}

TEST(ReaderMissTable, MatchesANodesMissesAgainstTheMachineStallsTheMonitorSaw) {
  m::StallLogs stalls;
  stalls.per_cpu.push_back(std::make_unique<m::StallLog>());
  stalls.running = true;
  stalls.per_cpu[0]->add(kT0 - 2 * kMs, kT0 + 10 * kMs);  // covers the first miss below
  m::MissLog log({"hand/joint_state"}, 0, 8, &stalls);
  m::ReaderMissTable table;
  table.update(log.summary(), {servo_with(0)});
  // Two misses at the monitor, one in the stall; the servo counts three.
  log.record(0, miss_at(kT0, MissCause::kDeliveryLate));
  log.record(0, miss_at(kT0 + 100 * kMs, MissCause::kDeliveryLate));
  auto rows = table.update(log.summary(), {servo_with(3)});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].machine_stall, 1u);
  EXPECT_EQ(rows[0].missed, 2u);
  EXPECT_EQ(rows[1].machine_stall, 1u);  // as many as the monitor's stalled periods
  EXPECT_EQ(rows[1].missed, 3u);
  // The credit is spent: a later miss with no stall is not the machine's.
  rows = table.update(log.summary(), {servo_with(4)});
  EXPECT_EQ(rows[1].machine_stall, 1u);
}
