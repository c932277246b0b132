// tweezers-trials: the main job. Runs the whole multi-process pipeline under
// tweezers-launch, resets the simulator per trial over system/trial, and reports per
// scenario how often the hand catches the grain and why it fails.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/idle_poll.hpp"
#include "common/run_main.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/security_check.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/teardown_deadline.hpp"
#include "services/trials/options.hpp"
#include "services/trials/run_configs.hpp"
#include "services/trials/run_output.hpp"
#include "services/trials/runner.hpp"
#include "services/trials/scenario_run.hpp"
#include "services/trials/timer_floor.hpp"
#include "services/trials/video_tap.hpp"

namespace fs = std::filesystem;
namespace tr = tweezers::runtime;
using namespace tweezers::trials;

namespace {

std::string bin_dir() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().string();
}

// --security: inherited by the launcher and, through it, every node. A missing or bad
// file is refused before anything starts.
void use_security(const std::string& dir) {
  ::setenv("TWEEZERS_SECURITY_DIR", fs::absolute(dir).c_str(), 1);
  if (const auto files = tr::resolve_security({}, "trials")) {
    tr::check_security_files(*files, static_cast<long long>(std::time(nullptr)));
  }
}

void make_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create --out '" + dir + "': " + ec.message());
}

// The pipeline under tweezers-launch, unless attached to one already running.
void launch(std::optional<PipelineProcess>& pipeline, const Options& o,
            const std::vector<std::string>& args) {
  if (o.attach) return;
  if (std::error_code ec; !fs::is_regular_file(o.launch_file, ec)) {
    throw std::runtime_error("launch file '" + o.launch_file + "' does not exist");
  }
  pipeline.emplace(args, o.out_dir + "/pipeline.log");
}

// A secured pipeline can come up with two participants whose authentication handshake
// never ends (Fast DDS 2.9.1, docs/design/security-model.md): their link stays unmatched
// on both sides, and a loaded machine can meet it twice in a row. A launched pipeline
// that is not ready in time is started again, up to --start-attempts starts, each time
// with a warning naming what was not up.
void wait_ready(Runner& runner, std::optional<PipelineProcess>& pipeline, const Options& o,
                const std::vector<std::string>& args, tweezers::common::Logger& log) {
  for (int start = 1;; ++start) {
    try {
      runner.wait_ready(pipeline ? &*pipeline : nullptr);
      return;
    } catch (const NotReady& e) {
      if (!pipeline || start >= o.start_attempts) throw;
      log.warn("%s; starting the pipeline again (start %d of at most %d)", e.what(), start + 1,
               o.start_attempts);
      pipeline.reset();
      runner.forget_nodes();
      pipeline.emplace(args, o.out_dir + "/pipeline.log");
    }
  }
}

RunInfo run_info(const Options& o, const RunResults& r, const TimerFloor* floor,
                 const std::string& qos) {
  RunInfo info{o.seed,
               o.realtime,
               o.domain,
               o.launch_file,
               static_cast<double>(tweezers::common::monotonic_ns() - r.t0_ns) / 1e9,
               floor != nullptr,
               floor ? floor->lateness_us() : tweezers::common::Summary{},
               floor ? floor->priority() : 0,
               o.idle_poll};
  info.provenance = tweezers::common::collect_provenance(run_config_files(o.launch_file, qos));
  return info;
}

// The report's files and what goes on stdout; true when every trial had an outcome.
bool report(const Options& o, RunResults& r, const RunInfo& info,
            const std::optional<PipelineProcess>& pipeline, const tr::ShutdownSignal& shutdown,
            tweezers::common::Logger& log) {
  std::optional<RestartReport> restarts;  // not known when attached to a running pipeline
  if (pipeline) {
    restarts = settled_restarts(o.out_dir + "/pipeline.log", [&] { return shutdown.requested(); });
    mark_restart_overlaps(*restarts, r.records);
  }
  const RestartReport* rs = restarts ? &*restarts : nullptr;
  const WrittenReport w = write_report(o.out_dir, info, r, rs, plot_script_path(bin_dir()), log);
  if (o.json) {
    std::puts(w.json.c_str());
  } else {
    std::fputs(format_run_text(info, r, rs, o.out_dir, w.plots).c_str(), stdout);
  }
  if (!r.all_decided) log.error("some trials produced no outcome within --trial-timeout");
  return r.all_decided;
}

}  // namespace

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  tweezers::common::Cli cli(
      "tweezers-trials",
      "Runs simulated grasp trials of the whole pipeline (sim, tracker, servo, monitor as separate "
      "processes under tweezers-launch) and reports success rate, time to grasp, failure causes, "
      "deadline misses and end-to-end latency per scenario.");
  declare_options(cli, declare_video_options);
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log("trials", tweezers::common::LogLevel::kWarn);
  return tweezers::common::run_main(log, [&]() -> int {
    tr::configure_logger(cli, log);
    const Options o = read_options(cli);
    const std::string qos = tr::resolve_qos_file(o.qos);
    if (cli.has("security")) use_security(cli.get("security"));
    make_out_dir(o.out_dir);
    const VideoOptions video_options = read_video_options(cli, o.out_dir, o.realtime);
    if (video_options.enabled()) check_video_output(video_options);  // before any process starts
    const std::vector<std::string> args = launch_command(o, bin_dir(), qos);
    std::optional<PipelineProcess> pipeline;
    launch(pipeline, o, args);
    // Before the runner's own participant, so the whole run, start-up included, is polled.
    std::optional<tweezers::common::IdlePoller> idle_poller;
    if (o.idle_poll) idle_poller.emplace(log);
    // The runner's result must not wait on a teardown that Fast DDS can hang in.
    tr::TeardownDeadline teardown(std::chrono::seconds(15), log);
    tr::Node node({.name = "trials", .domain_id = o.domain, .qos_file = qos}, log);
    Runner runner(o, node, shutdown);
    std::optional<VideoTap> video;
    if (video_options.enabled()) video.emplace(node.options(), video_options, log);
    tr::ArmTeardown arm_teardown(teardown, 1);
    if (!o.json) std::fprintf(stderr, "waiting for the pipeline (domain %d)...\n", o.domain);
    wait_ready(runner, pipeline, o, args, log);
    std::optional<TimerFloor> floor;
    if (o.realtime) floor.emplace(o.floor_priority, log);
    RunResults results = run_scenarios(o, runner, video ? &*video : nullptr,
                                       pipeline ? &*pipeline : nullptr, shutdown);
    runner.stop_trials();
    const bool video_ok = !video || video->finish(log);
    if (floor) floor->stop();
    const RunInfo info = run_info(o, results, floor ? &*floor : nullptr, qos);
    const bool decided = report(o, results, info, pipeline, shutdown, log);
    const int rc = decided && video_ok && !shutdown.requested() ? 0 : 1;
    arm_teardown.result(rc);
    return rc;
  });
}
