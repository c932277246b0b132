// The study's terminal table (declared in study_report.hpp).
#include <cstdarg>
#include <cstdio>

#include "services/study/study_report.hpp"

namespace tweezers::study {

namespace {

std::string line(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

const MetricSummary& metric(const CellSummary& s, const std::string& name) {
  for (const auto& [n, m] : s.metrics)
    if (n == name) return m;
  static const MetricSummary none;
  return none;
}

// A median, or "-" where no trial had the metric.
std::string med(const CellSummary& s, const std::string& name, const char* fmt) {
  const MetricSummary& m = metric(s, name);
  if (m.count == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, m.median);
  return buf;
}

}  // namespace

std::string format_table(const StudyReport& r) {
  std::string out = line("study %s: seed %llu, %zu trials per cell%s, baseline %s\n",
                         r.study.c_str(), static_cast<unsigned long long>(r.seed), r.trials,
                         r.shard.count > 1 ? (" (shard " + std::to_string(r.shard.index) + "/" +
                                              std::to_string(r.shard.count) + ")")
                                                 .c_str()
                                           : "",
                         r.baseline.c_str());
  out += line("%-26s %-11s %4s %7s %13s %22s %7s %7s %7s %8s %6s %6s %7s %7s  %s\n", "variant",
              "scenario", "n", "success", "95% CI", "vs baseline [95% CI]", "McNemar", "ttg",
              "td err", "td jerk", "slips", "turns", "v close", "margin", "failures");
  out += line("%-26s %-11s %4s %7s %13s %22s %7s %7s %7s %8s %6s %6s %7s %7s\n", "", "", "", "", "",
              "[pp]", "p", "[ms]", "[px]", "[m/s^3]", "", "", "[m/s]", "[m/s]");
  for (const auto& c : r.cells) {
    const CellSummary s = summarize_cell(r, c);
    std::string diff = "-", p = "-";
    if (s.paired) {
      diff =
          line("%+6.1f [%+6.1f,%+6.1f]", 100.0 * s.diff, 100.0 * s.diff_low, 100.0 * s.diff_high);
      p = line("%.3g", s.mcnemar_p);
    }
    std::string failures;
    for (const auto& [name, k] : s.outcomes) {
      if (!failures.empty()) failures.append(" ");
      failures.append(name).append("=").append(std::to_string(k));
    }
    out += line(
        "%-26s %-11s %4zu %6.1f%% %5.1f-%5.1f%% %22s %7s %7s %7s %8s %6s %6s %7s %7s  %s\n",
        c.variant.c_str(), c.scenario.c_str(), s.n, 100.0 * s.rate, 100.0 * s.ci_low,
        100.0 * s.ci_high, diff.c_str(), p.c_str(), med(s, "time_to_grasp_ms", "%.0f").c_str(),
        med(s, "touchdown_error_px", "%.1f").c_str(), med(s, "touchdown_jerk_m_s3", "%.0f").c_str(),
        med(s, "slip_events", "%.0f").c_str(), med(s, "turn_events_air", "%.0f").c_str(),
        med(s, "close_rel_speed_m_s", "%.3f").c_str(), med(s, "flip_margin_m_s", "%.3f").c_str(),
        failures.empty() ? "-" : failures.c_str());
  }
  out +=
      "Medians over the cell's trials where the metric applies; td = the 30 ms after the "
      "tips touch the table; margin = flip speed - grain-to-tip speed at the touch.\n";
  return out;
}

}  // namespace tweezers::study
