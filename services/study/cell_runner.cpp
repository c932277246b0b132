#include "services/study/cell_runner.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/child_process.hpp"

namespace tweezers::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string tail(const std::string& path, std::size_t lines) {
  std::ifstream f(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(f, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out += all[i] + "\n";
  return out;
}

std::string join(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (auto v : seeds) {
    if (!s.empty()) s.append(",");
    s.append(std::to_string(v));
  }
  return s;
}

}  // namespace

TraceParams trace_params(const std::string& launch_file, const std::string& scenario) {
  const fs::path root = fs::path(launch_file).parent_path().parent_path();
  TraceParams p;
  const YAML::Node sim = YAML::LoadFile((root / "services/sim.yaml").string());
  p.flip_speed_m_s = sim["world"]["flip_speed"].as<double>();
  const YAML::Node sc = YAML::LoadFile((root / "scenarios" / (scenario + ".yaml")).string());
  p.grain_radius_m = sc["target"]["radius"].as<double>();
  return p;
}

std::vector<TrialResult> read_cell(const CellRun& run, const std::string& report_path) {
  std::ifstream f(report_path);
  if (!f) throw std::runtime_error(report_path + ": no report");
  json j;
  try {
    j = json::parse(f);
  } catch (const json::exception& e) {
    throw std::runtime_error(report_path + ": " + e.what());
  }
  const TraceParams params = trace_params(run.launch_file, run.scenario);
  std::vector<TrialResult> out;
  const json& trials = j.at("trials");
  if (trials.size() != run.seeds.size())
    throw std::runtime_error(report_path + ": " + std::to_string(trials.size()) +
                             " trials, asked for " + std::to_string(run.seeds.size()));
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const json& t = trials[i];
    TrialResult r;
    r.index = run.indexes[i];
    r.seed = t.at("seed").get<std::uint64_t>();
    if (r.seed != run.seeds[i])
      throw std::runtime_error(report_path + ": trial " + std::to_string(i) + " ran seed " +
                               std::to_string(r.seed) + ", asked for " +
                               std::to_string(run.seeds[i]));
    r.outcome = t.at("outcome").get<std::string>();
    const double ttg =
        t.at("time_to_grasp_ms").is_number() ? t["time_to_grasp_ms"].get<double>() : -1.0;
    if (r.outcome == "grasped" && ttg >= 0.0) r.time_to_grasp_ms = ttg;
    const fs::path trace = fs::path(report_path).parent_path() /
                           ("trace_" + run.scenario + "_" +
                            std::to_string(t.at("trial_id").get<std::uint64_t>()) + ".csv");
    if (fs::exists(trace)) {
      r.metrics = trace_metrics(trace.string(), params);
      if (!run.keep_traces) fs::remove(trace);
    }
    out.push_back(r);
  }
  return out;
}

std::vector<TrialResult> run_cell(const CellRun& run) {
  fs::create_directories(run.out_dir);
  const std::string report = run.out_dir + "/report.json";
  fs::remove(report);
  const std::string log = run.out_dir + "/trials.log";
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (log_fd < 0 || null_fd < 0) throw std::runtime_error("cannot open " + log);
  const std::vector<std::string> argv = {run.trials_bin,
                                         "--launch",
                                         run.launch_file,
                                         "--scenario",
                                         run.scenario,
                                         "--seeds",
                                         join(run.seeds),
                                         "--trace",
                                         "--json",
                                         "--out",
                                         run.out_dir,
                                         "--domain",
                                         std::to_string(run.domain),
                                         "--trial-timeout",
                                         std::to_string(run.trial_timeout_s)};
  pid_t pid = -1;
  try {
    pid = common::spawn_process(argv,
                                {.stdout_fd = null_fd, .stderr_fd = log_fd, .stdin_null = true});
  } catch (...) {
    ::close(log_fd);
    ::close(null_fd);
    throw;
  }
  ::close(log_fd);
  ::close(null_fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!fs::exists(report)) {
    throw std::runtime_error("tweezers-trials (" + run.scenario + ", " + run.launch_file +
                             ") wrote no report; " + log + " ends with:\n" + tail(log, 15));
  }
  return read_cell(run, report);
}

}  // namespace tweezers::study
