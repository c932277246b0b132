#include "services/trials/report.hpp"

#include <cstdarg>
#include <cstdio>

#include "common/json.hpp"

namespace tweezers::trials {

namespace {

std::string line(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

void summary_json(common::JsonWriter& j, const common::Summary& s) {
  j.begin_object().key("count").value(s.count).key("p50").value(s.p50).key("p95").value(s.p95);
  j.key("p99").value(s.p99).key("max").value(s.max).key("mean").value(s.mean).end_object();
}

}  // namespace

std::string format_table(const std::vector<ScenarioSummary>& summaries) {
  std::string out;
  out += line("%-12s %6s %8s %15s %9s %9s  %-40s %8s %9s %9s\n", "scenario", "trials", "success",
              "95% CI", "ttg p50", "ttg p95", "failures", "dl miss", "e2e p50", "e2e p99");
  out += line("%-12s %6s %8s %15s %9s %9s  %-40s %8s %9s %9s\n", "", "", "", "", "[ms]", "[ms]", "",
              "", "[us]", "[us]");
  for (const auto& s : summaries) {
    std::string failures;
    for (std::size_t i = 1; i < kOutcomeNames.size(); ++i) {
      if (s.outcomes[i] == 0) continue;
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on a chained operator+.
      if (!failures.empty()) failures.append(" ");
      failures.append(kOutcomeNames[i]).append("=").append(std::to_string(s.outcomes[i]));
    }
    out += line("%-12s %6zu %7.1f%% %6.1f-%5.1f%% %9.1f %9.1f  %-40s %8llu %9.0f %9.0f\n",
                s.scenario.c_str(), s.trials, 100.0 * s.success_rate, 100.0 * s.success_ci.low,
                100.0 * s.success_ci.high, s.time_to_grasp_ms.p50, s.time_to_grasp_ms.p95,
                failures.empty() ? "-" : failures.c_str(),
                static_cast<unsigned long long>(s.deadline_misses), s.e2e_latency_us.p50,
                s.e2e_latency_us.p99);
  }
  for (const auto& s : summaries) {
    // Real time only: lockstep has no deadlines.
    if (s.frames_published == 0 || s.lockstep_cycle.cycle_us.count > 0) continue;
    std::string readers;
    for (const auto& [reader, n] : s.misses_by_reader) {
      if (!readers.empty()) readers.append(", ");
      readers.append(reader).append(" ").append(std::to_string(n));
    }
    out += line(
        "%-12s deadline misses %llu over %llu frames published (%.3f%%)%s%s\n", s.scenario.c_str(),
        static_cast<unsigned long long>(s.deadline_misses),
        static_cast<unsigned long long>(s.frames_published),
        100.0 * static_cast<double>(s.deadline_misses) / static_cast<double>(s.frames_published),
        readers.empty() ? "" : ": ", readers.c_str());
  }
  bool any_cycle = false;
  for (const auto& s : summaries) any_cycle = any_cycle || s.lockstep_cycle.cycle_us.count > 0;
  if (!any_cycle) return out;
  out += line("\n%-12s %22s %14s %14s %14s %14s\n", "lockstep", "frame cycle p50/p99",
              "tracker p50", "servo p50", "command p50", "sim p50");
  out += line("%-12s %22s %14s %14s %14s %14s\n", "", "[us]", "[us]", "[us]", "[us]", "[us]");
  for (const auto& s : summaries) {
    const CycleBreakdown& c = s.lockstep_cycle;
    if (c.cycle_us.count == 0) continue;
    out +=
        line("%-12s %14.0f/%7.0f %14.0f %14.0f %14.0f %14.0f\n", s.scenario.c_str(), c.cycle_us.p50,
             c.cycle_us.p99, c.tracker_us.p50, c.servo_us.p50, c.command_us.p50, c.sim_us.p50);
  }
  return out;
}

std::string format_timer_floor(const RunInfo& info) {
  if (!info.timer_floor_measured) return "";
  const std::string sched = info.timer_floor_priority > 0
                                ? "SCHED_FIFO " + std::to_string(info.timer_floor_priority)
                                : std::string("normal scheduling");
  return line(
      "timer floor (plain 1 kHz sleep loop in the same run, %s%s): lateness p50 %.0f us, "
      "p99 %.0f us, max %.0f us over %zu wake-ups\n",
      sched.c_str(), info.idle_poll ? ", CPUs idle-polled" : "", info.timer_floor_us.p50,
      info.timer_floor_us.p99, info.timer_floor_us.max, info.timer_floor_us.count);
}

std::string format_json(const RunInfo& info, const std::vector<ScenarioSummary>& summaries,
                        const std::vector<std::pair<std::string, std::vector<TrialRecord>>>& trials,
                        const std::vector<std::string>& plots, const RestartReport* restarts,
                        double restarts_t0_s) {
  common::JsonWriter j;
  j.begin_object();
  j.key("seed").value(info.base_seed).key("mode").value(info.realtime ? "realtime" : "lockstep");
  j.key("domain").value(info.domain).key("launch").value(info.launch_file);
  j.key("wall_s").value(info.wall_s);
  j.key("idle_poll").value(info.idle_poll);
  if (info.timer_floor_measured) {
    j.key("timer_floor_lateness_us");
    summary_json(j, info.timer_floor_us);
    j.key("timer_floor_fifo_priority").value(info.timer_floor_priority);
  }
  j.key("scenarios").begin_array();
  for (const auto& s : summaries) {
    j.begin_object().key("scenario").value(s.scenario).key("trials").value(s.trials);
    j.key("grasped").value(s.grasped).key("success_rate").value(s.success_rate);
    j.key("success_ci95")
        .begin_array()
        .value(s.success_ci.low)
        .value(s.success_ci.high)
        .end_array();
    j.key("time_to_grasp_ms");
    summary_json(j, s.time_to_grasp_ms);
    j.key("outcomes").begin_object();
    for (std::size_t i = 0; i < kOutcomeNames.size(); ++i)
      j.key(kOutcomeNames[i]).value(s.outcomes[i]);
    j.end_object();
    j.key("deadline_misses").value(s.deadline_misses).key("frames").value(s.frames);
    if (s.frames_published > 0) {
      j.key("frames_published").value(s.frames_published);
      j.key("deadline_misses_by_reader").begin_object();
      for (const auto& [reader, n] : s.misses_by_reader) j.key(reader).value(n);
      j.end_object();
    }
    j.key("e2e_latency_us");
    summary_json(j, s.e2e_latency_us);
    j.key("trials_per_second").value(s.trials_per_second);
    if (s.lockstep_cycle.cycle_us.count > 0) {
      const CycleBreakdown& c = s.lockstep_cycle;
      j.key("lockstep_cycle_us").begin_object();
      j.key("cycle");
      summary_json(j, c.cycle_us);
      j.key("tracker");
      summary_json(j, c.tracker_us);
      j.key("servo");
      summary_json(j, c.servo_us);
      j.key("command");
      summary_json(j, c.command_us);
      j.key("sim");
      summary_json(j, c.sim_us);
      j.end_object();
    }
    j.end_object();
  }
  j.end_array();
  j.key("trials").begin_array();
  for (const auto& [scenario, records] : trials) {
    for (const auto& r : records) {
      j.begin_object().key("scenario").value(scenario).key("trial_id").value(r.trial_id);
      j.key("seed").value(r.seed).key("outcome").value(outcome_name(r.outcome));
      j.key("time_to_grasp_ms").value(r.time_to_grasp_s >= 0 ? r.time_to_grasp_s * 1e3 : -1.0);
      j.key("wall_s").value(r.wall_s).key("restart_overlap").value(r.restart_overlap);
      j.end_object();
    }
  }
  j.end_array();
  j.key("plots").array(plots);
  if (restarts) {
    j.key("restarts");
    restarts_json(j, *restarts, restarts_t0_s);
  }
  j.key("provenance");
  common::write_provenance(j, info.provenance);
  j.end_object();
  return j.str();
}

}  // namespace tweezers::trials
