// tweezers-study: runs a study file's variants crossed with its scenarios on the real
// pipeline (tweezers-trials, lockstep, paired seeds), or merges shard reports.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/child_process.hpp"
#include "common/cli.hpp"
#include "common/config.hpp"
#include "common/run_main.hpp"
#include "services/study/cell_runner.hpp"
#include "services/study/config_tree.hpp"
#include "services/study/seeds.hpp"
#include "services/study/study_report.hpp"

namespace fs = std::filesystem;
using namespace tweezers::study;
using tweezers::common::CliError;

namespace {

std::string bin_dir() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

// Plots through the matplotlib script installed beside this binary; a machine without
// python3-matplotlib gets the report without plots and a warning saying so.
void plot(const std::string& report, const std::string& out_dir) {
  const std::string script = bin_dir() + "/tweezers-study-plot";
  if (!fs::exists(script)) {
    std::fprintf(stderr, "tweezers-study: no %s: no plots\n", script.c_str());
    return;
  }
  // Debian's interpreter, which python3-matplotlib belongs to, before any other on PATH.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' '" + report + "' '" + out_dir + "' >&2";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "tweezers-study: plotting failed (python3-matplotlib installed?)\n");
}

void emit(const StudyReport& r, const std::string& out_dir, bool json) {
  fs::create_directories(out_dir);
  const std::string path = out_dir + "/report.json";
  write_file(path, to_json(r).dump(1));
  if (r.shard.count == 1) plot(path, out_dir);
  if (json) {
    std::puts(to_json(r).dump(1).c_str());
  } else {
    std::fputs(format_table(r).c_str(), stdout);
    std::printf("report: %s\n", path.c_str());
  }
}

bool all_decided(const StudyReport& r) {
  for (const auto& c : r.cells)
    for (const auto& t : c.trials)
      if (t.outcome == "no_result") return false;
  return true;
}

int run(const tweezers::common::Cli& cli, const std::string& file) {
  const Study study = load_study_file(file);
  const long long trials = cli.has("trials") ? cli.get_int("trials") : study.trials;
  if (trials < 1 || trials > 100000) throw CliError("--trials must be 1..100000");
  const std::uint64_t seed =
      cli.has("seed") ? static_cast<std::uint64_t>(cli.get_int("seed")) : study.seed;
  const Shard shard = parse_shard(cli.get("shard"));
  const std::string out = cli.get("out");
  const int domain = static_cast<int>(cli.get_int("domain"));
  if (domain < 0 || domain > 232) throw CliError("--domain must be 0..232");
  const std::string launch = cli.get("launch");
  if (!fs::is_regular_file(launch)) throw CliError("--launch '" + launch + "' does not exist");
  // Every variant's tree first: a bad override stops the study before any trial.
  std::vector<std::string> launches;
  for (const auto& v : study.variants)
    launches.push_back(
        write_config_tree(launch, out + "/configs/" + v.name, v.set, study.scenarios));
  StudyReport report = empty_report(study, static_cast<std::size_t>(trials), seed, shard);
  const auto indexes = shard_indexes(static_cast<std::size_t>(trials), shard);
  const std::size_t cells = study.variants.size() * study.scenarios.size();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t done = 0, trials_run = 0;
  for (std::size_t vi = 0; vi < study.variants.size(); ++vi) {
    for (const auto& scenario : study.scenarios) {
      CellRun cr;
      cr.trials_bin = bin_dir() + "/tweezers-trials";
      cr.launch_file = launches[vi];
      cr.scenario = scenario;
      cr.indexes = indexes;
      const auto& known = known_scenarios();
      const auto si = static_cast<std::uint64_t>(std::find(known.begin(), known.end(), scenario) -
                                                 known.begin());
      for (auto i : indexes) cr.seeds.push_back(trial_seed(seed, si, i));
      cr.out_dir = out + "/runs/" + study.variants[vi].name + "/" + scenario;
      cr.domain = domain;
      cr.trial_timeout_s = cli.get_double("trial-timeout");
      cr.keep_traces = cli.has("keep-traces");
      Cell cell{study.variants[vi].name, scenario, {}};
      if (!indexes.empty()) cell.trials = run_cell(cr);
      std::size_t grasped = 0;
      for (const auto& t : cell.trials) grasped += t.outcome == "grasped";
      trials_run += cell.trials.size();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "study: cell %zu/%zu %s/%s: %zu/%zu grasped (%.0f s so far)\n", ++done,
                   cells, cell.variant.c_str(), scenario.c_str(), grasped, cell.trials.size(),
                   wall);
      report.cells.push_back(std::move(cell));
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file(out + "/run.json",
             "{\"wall_s\": " + std::to_string(wall) +
                 ", \"trials\": " + std::to_string(trials_run) + ", \"trials_per_second\": " +
                 std::to_string(wall > 0 ? static_cast<double>(trials_run) / wall : 0.0) + "}");
  std::fprintf(stderr, "study: %zu trials in %.1f s (%.2f trials/s)\n", trials_run, wall,
               wall > 0 ? static_cast<double>(trials_run) / wall : 0.0);
  emit(report, out, cli.has("json"));
  return all_decided(report) ? 0 : 1;
}

int merge(const tweezers::common::Cli& cli, const std::vector<std::string>& files) {
  if (files.empty()) throw CliError("merge needs the shards' report.json files");
  std::vector<StudyReport> shards;
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw std::runtime_error(f + ": cannot read");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(f + ": " + e.what());
    }
    shards.push_back(from_json(j, f));
  }
  const StudyReport merged = merge_reports(shards);
  emit(merged, cli.get("out"), cli.has("json"));
  return all_decided(merged) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  tweezers::common::Cli cli(
      "tweezers-study",
      "Runs a study (config/studies/*.yaml: variants of the configuration crossed with "
      "scenarios, every variant on the same trial seeds) on the real pipeline through "
      "tweezers-trials in lockstep, and reports success with 95% intervals, the paired "
      "difference against the baseline and metrics from every trial's trace; or merges the "
      "reports of shards into the report of one unsharded run.");
  cli.positional("COMMAND", "run STUDY_FILE | merge REPORT.json...");
  cli.option("trials", "N", "trials per cell (default: the study file's)");
  cli.option("seed", "S", "base seed (default: the study file's)");
  cli.option("shard", "I/N", "run only the trials whose index is I modulo N", "0/1");
  cli.option("out", "DIR", "where configs, runs, report.json and plots go", "out/study");
  cli.option("domain", "ID", "DDS domain id of the pipelines (one at a time)", "0");
  cli.option("launch", "FILE", "the launch file whose config tree the variants copy",
             "config/launch/sim.yaml");
  cli.option("trial-timeout", "S", "wall-clock limit of one trial", "30");
  cli.flag("keep-traces", "keep every trial's trace CSV under --out/runs");
  cli.flag("json", "print the JSON report on stdout instead of the table");
  cli.epilog(
      "Progress goes to stderr. Exit status: 0 when every trial produced an outcome, 1 "
      "otherwise or on error, 2 on bad options.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  // A study file that is not valid is a usage error of this tool, like a bad option.
  return tweezers::common::run_main("tweezers-study", {.config = 2}, [&]() -> int {
    const auto& pos = cli.positionals();
    if (pos.empty()) throw CliError("give a command: run STUDY_FILE or merge REPORT.json...");
    if (pos[0] == "run") {
      if (pos.size() != 2) throw CliError("run takes one study file");
      return run(cli, pos[1]);
    }
    if (pos[0] == "merge") return merge(cli, {pos.begin() + 1, pos.end()});
    throw CliError("unknown command '" + pos[0] + "' (run or merge)");
  });
}
