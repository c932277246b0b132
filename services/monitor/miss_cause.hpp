#pragma once
// Why a reader missed its deadline, on plain stamps. A miss is a gap between two samples
// taken by a reader that is longer than the deadline; it ran out at `expired` (the first
// sample's take plus the deadline). Where the next sample was at that instant names the
// stage that was late:
//   - not yet written: the writer was late;
//   - written but not yet in the reader's history: the delivery was late (transport,
//     middleware, or the reader's process not scheduled to receive it);
//   - in the reader's history but not taken, or the reader still busy with the previous
//     sample (its delivery thread cannot receive while it runs): the reader was busy.
// Stamps missing or out of order (a clock step, two hosts' clocks off PTP) leave the miss
// unexplained and counted as such, never guessed (a reception up to 50 us before the
// writer's stamp is the mapping of DDS's wall-clock stamp, not a clock problem). A node's reader,
// whose stamps the monitor does not see, gets writer_late when the monitor saw the same writer
// late, else delivery_or_reader (reader_misses.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>

namespace tweezers::monitor {

enum class MissCause : std::uint8_t {
  kWriterLate,
  kDeliveryLate,
  kReaderBusy,
  kDeliveryOrReader,
  kUnexplained
};
inline constexpr std::size_t kMissCauseCount = 5;

// "writer_late", "delivery_late", "reader_busy", "delivery_or_reader", "unexplained": the
// Prometheus label values.
const char* miss_cause_name(MissCause cause) noexcept;

// One sample at one reader, on the reader's time base; 0 = not stamped.
struct SampleStamps {
  std::uint64_t written_ns = 0;   // the writer's stamp (Trace, or the message's stamp_ns)
  std::uint64_t received_ns = 0;  // into the reader's history (DDS reception time)
  std::uint64_t taken_ns = 0;     // the reader took it
  std::uint64_t done_ns = 0;      // the reader was done with it (its thread free again)
};

struct GapMiss {
  std::uint64_t expired_ns = 0;  // when the deadline ran out
  std::uint64_t gap_ns = 0;      // take to take
  std::uint64_t periods = 0;     // deadline periods missed: gap / deadline, at least 1
  std::uint64_t excess_ns = 0;   // gap - deadline: how late, to set against the timer floor
  MissCause cause = MissCause::kUnexplained;
};

// The miss between two consecutive samples at one reader, if the gap between their takes
// is longer than deadline_ns (0: no deadline, never a miss).
std::optional<GapMiss> attribute_gap(const SampleStamps& previous, const SampleStamps& next,
                                     std::uint64_t deadline_ns) noexcept;

}  // namespace tweezers::monitor
