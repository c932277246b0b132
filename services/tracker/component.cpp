// The tracker's whole command line, as a component: tweezers-tracker's main() and a
// composed process (compose/) both run it (services/tracker/component.hpp).
#include "services/tracker/component.hpp"

#include <cstdio>
#include <exception>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "runtime/options.hpp"
#include "services/tracker/config.hpp"
#include "services/tracker/node.hpp"
#include "services/tracker/offline.hpp"

namespace tweezers::tracker {

int tracker_component(int argc, char** argv, runtime::ShutdownSignal& shutdown) {
  common::Cli cli("tweezers-tracker",
                  "Finds the target disc and the tweezers tip in camera frames. Without "
                  "--image/--video it runs as the DDS node camera/frame -> vision/features.");
  runtime::add_node_options(cli, "tracker", "config/services/tracker.yaml");
  cli.multi("image", "FILE", "offline: PNG/PGM files processed in order as one sequence")
      .option("video", "FILE", "offline: a video file processed frame by frame")
      .option("fps", "HZ", "offline: frame rate that stamps the sequence (velocities in px/s)",
              "1000")
      .option("exposure-us", "US", "offline: exposure time of the frames (motion blur)", "0")
      .flag("json", "offline: one JSON object per frame on stdout")
      .epilog(
          "Exit codes: 0 ok, 1 a frame or file failed (the rest was still processed) or "
          "the node failed, 2 usage error.\nExample: tweezers-tracker --config "
          "config/services/tracker.yaml --image f0.png f1.png --json");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("tracker");
  return common::run_main(log, [&]() -> int {
    runtime::configure_logger(cli, log);
    const tracker::TrackerConfig config = tracker::load_tracker_config(cli.get("config"));
    const bool images = !cli.get_all("image").empty();
    if (!images && !cli.has("video")) return tracker::run_node(cli, config, log, shutdown);
    if (images && cli.has("video")) throw common::CliError("give --image or --video, not both");
    const double fps = cli.get_double("fps");
    if (!(fps > 0.0)) throw common::CliError("--fps must be positive");
    const auto period_ns = static_cast<std::uint64_t>(1e9 / fps);
    const long long exposure_us = cli.get_int("exposure-us");
    if (exposure_us < 0 || exposure_us > 1'000'000)
      throw common::CliError("--exposure-us must be 0..1000000");
    const bool json = cli.has("json");
    tracker::Tracker t(config);
    auto sink = [&](const tracker::OfflineFrame& f) {
      if (!f.ok) log.error("%s: %s", f.source.c_str(), f.error.c_str());
      const std::string line = json ? tracker::to_json(f) : tracker::to_text(f);
      std::printf("%s\n", line.c_str());
    };
    const tracker::OfflineSummary s =
        images ? tracker::run_images(t, cli.get_all("image"), period_ns, sink,
                                     static_cast<std::uint32_t>(exposure_us))
               : tracker::run_video(t, cli.get("video"), period_ns, sink,
                                    static_cast<std::uint32_t>(exposure_us));
    std::fflush(stdout);
    if (s.failed > 0) {
      log.error("%zu of %zu frames failed", s.failed, s.frames);
      return 1;
    }
    return 0;
  });
}

}  // namespace tweezers::tracker
