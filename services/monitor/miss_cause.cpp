#include "services/monitor/miss_cause.hpp"

namespace tweezers::monitor {

const char* miss_cause_name(MissCause cause) noexcept {
  switch (cause) {
    case MissCause::kWriterLate:
      return "writer_late";
    case MissCause::kDeliveryLate:
      return "delivery_late";
    case MissCause::kReaderBusy:
      return "reader_busy";
    case MissCause::kDeliveryOrReader:
      return "delivery_or_reader";
    case MissCause::kUnexplained:
      break;
  }
  return "unexplained";
}

namespace {

// DDS stamps the reception on the wall clock; mapped to the time base it may come out
// a little before the writer's stamp of a sample delivered in microseconds.
constexpr std::uint64_t kReceptionToleranceNs = 50'000;

MissCause cause_at(const SampleStamps& previous, const SampleStamps& next,
                   std::uint64_t expired) noexcept {
  // Each stage after the one before it: anything else is a clock problem, not a stage.
  if (next.written_ns == 0 || next.written_ns < previous.written_ns ||
      next.written_ns > next.taken_ns) {
    return MissCause::kUnexplained;
  }
  if (next.written_ns > expired) return MissCause::kWriterLate;
  // Written in time. Still busy with the previous sample when it ran out: the reader's
  // thread could neither receive nor take the next one.
  if (previous.done_ns > expired) return MissCause::kReaderBusy;
  if (next.received_ns == 0 || next.received_ns > next.taken_ns ||
      next.received_ns + kReceptionToleranceNs < next.written_ns) {
    return MissCause::kUnexplained;
  }
  return next.received_ns > expired ? MissCause::kDeliveryLate : MissCause::kReaderBusy;
}

}  // namespace

std::optional<GapMiss> attribute_gap(const SampleStamps& previous, const SampleStamps& next,
                                     std::uint64_t deadline_ns) noexcept {
  if (deadline_ns == 0 || previous.taken_ns == 0 || next.taken_ns <= previous.taken_ns) {
    return std::nullopt;
  }
  const std::uint64_t gap = next.taken_ns - previous.taken_ns;
  if (gap <= deadline_ns) return std::nullopt;
  GapMiss m;
  m.expired_ns = previous.taken_ns + deadline_ns;
  m.gap_ns = gap;
  m.periods = gap / deadline_ns;
  m.excess_ns = gap - deadline_ns;
  m.cause = cause_at(previous, next, m.expired_ns);
  return m;
}

}  // namespace tweezers::monitor
