#pragma once
// The attributed deadline misses as JSON values, for the monitor's report lines and the
// dashboard: the monitor's misses (per topic and cause, the latest one by one) and the
// per-reader table.
#include <cstddef>
#include <vector>

#include "common/json.hpp"
#include "services/monitor/miss_log.hpp"
#include "services/monitor/reader_misses.hpp"

namespace tweezers::monitor {

// An object: reader, timer floor, events, per topic {events, periods} by cause, events
// within the floor and in trials and the longest one, and the latest recent_max misses
// (oldest first).
void write_miss_summary(common::JsonWriter& j, const MissSummary& m, std::size_t recent_max);
// An array of {topic, reader, missed, causes: {cause: periods}}.
void write_reader_misses(common::JsonWriter& j, const std::vector<ReaderMisses>& readers);

}  // namespace tweezers::monitor
