#pragma once
// A report in the Prometheus text exposition format (version 0.0.4), for Grafana:
// counters are running totals since the monitor started; latencies and loop lateness are
// histograms (cumulative _bucket, _sum, _count) on the bounds of
// common/latency_buckets.hpp, so rate() and sums across hosts work; gauges are the
// latest values.
#include <string>
#include <string_view>

#include "services/monitor/report.hpp"

namespace tweezers::monitor {

std::string format_prometheus(const Report& r);

// Escapes a label value: backslash, double quote and newline.
std::string escape_label(std::string_view value);
// Metric-name characters only ([a-zA-Z0-9_:]); anything else becomes '_'.
std::string sanitize_metric_name(std::string_view name);

}  // namespace tweezers::monitor
