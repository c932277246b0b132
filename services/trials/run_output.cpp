#include "services/trials/run_output.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "common/clock.hpp"
#include "services/trials/figures.hpp"

namespace tweezers::trials {

namespace {

double seconds(std::uint64_t ns) {
  return static_cast<double>(ns) / 1e9;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text << "\n";
  f.flush();
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

RestartReport settled_restarts(const std::string& log_path, const std::function<bool()>& stop) {
  RestartReport restarts = read_launch_log(log_path);
  const double pending = pending_restart_s(restarts);
  if (pending < 0.0) return restarts;
  const std::uint64_t until =
      common::monotonic_ns() + static_cast<std::uint64_t>(std::min(pending + 2.0, 10.0) * 1e9);
  while (pending_restart_s(restarts) >= 0.0 && common::monotonic_ns() < until && !stop()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    restarts = read_launch_log(log_path);
  }
  return restarts;
}

WrittenReport write_report(const std::string& out_dir, const RunInfo& info, const RunResults& r,
                           const RestartReport* restarts, const std::string& plot_script,
                           common::Logger& log) {
  const std::string path = out_dir + "/report.json";
  const double t0_s = seconds(r.t0_ns);
  // The figures' script reads the report, whose list of plots it then completes.
  write_file(path, format_json(info, r.summaries, r.records, {}, restarts, t0_s));
  write_figure_data(out_dir, r.shown, r.latency_us);
  WrittenReport out;
  out.plots = write_figures(out_dir, plot_script, r.shown, r.latency_us, log);
  out.json = format_json(info, r.summaries, r.records, out.plots, restarts, t0_s);
  write_file(path, out.json);
  return out;
}

std::string format_run_footer(const RunInfo& info, const std::string& out_dir,
                              const std::vector<std::string>& plots) {
  std::string s = std::string("mode: ") + (info.realtime ? "realtime" : "lockstep") + ", seed " +
                  std::to_string(info.base_seed) + "; report " + out_dir + "/report.json; plots:";
  for (const auto& p : plots) s += " " + p;
  return s + "\n";
}

std::string format_run_text(const RunInfo& info, const RunResults& r, const RestartReport* restarts,
                            const std::string& out_dir, const std::vector<std::string>& plots) {
  return format_table(r.summaries) + format_timer_floor(info) +
         (restarts ? format_restarts(*restarts, seconds(r.t0_ns)) : std::string()) +
         format_run_footer(info, out_dir, plots);
}

}  // namespace tweezers::trials
