// The frame grabber's command line and node, as a component (component.hpp): a camera
// (GigE Vision / USB3 Vision through Aravis, or V4L2), a video or an image sequence ->
// camera/frame, by loan (zero copy), at the configured rate or as fast as the source
// delivers.
#include "services/frame_grabber/component.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>
#include <optional>
#include <span>
#include <thread>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/role.hpp"
#include "runtime/shutdown.hpp"
#include "services/frame_grabber/aravis_factory.hpp"
#include "services/frame_grabber/config.hpp"
#include "services/frame_grabber/grab_stats.hpp"
#include "services/frame_grabber/publisher.hpp"
#include "services/frame_grabber/source_health.hpp"

using namespace tweezers;

namespace {

void fill_header(const frame_grabber::FrameInfo& info, std::uint32_t exposure_us, msgs::Frame& f) {
  f.trace(msgs::Trace{});
  f.trace().frame_seq(info.seq);
  // The source hands a frame over at the end of its exposure.
  const std::uint64_t exposure_ns = static_cast<std::uint64_t>(exposure_us) * 1000U;
  f.trace().exposure_ns(info.capture_ns > exposure_ns ? info.capture_ns - exposure_ns
                                                      : info.capture_ns);
  f.exposure_us(exposure_us);
  f.trial_id(0);
  f.width(static_cast<std::uint16_t>(info.width));
  f.height(static_cast<std::uint16_t>(info.height));
  f.roi_x(static_cast<std::uint16_t>(info.roi_x));
  f.roi_y(static_cast<std::uint16_t>(info.roi_y));
  f.sensor_width(static_cast<std::uint16_t>(info.sensor_width));
  f.sensor_height(static_cast<std::uint16_t>(info.sensor_height));
}

std::uint64_t realtime_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

int list_cameras() {
  const auto cameras = frame_grabber::list_cameras();
  std::printf("%-32s %-16s %-20s %-10s %s\n", "id", "vendor", "model", "interface", "address");
  for (const auto& c : cameras)
    std::printf("%-32s %-16s %-20s %-10s %s\n", c.id.c_str(), c.vendor.c_str(), c.model.c_str(),
                c.interface.c_str(), c.address.c_str());
  if (cameras.empty()) std::printf("(no GigE Vision or USB3 Vision camera found)\n");
  return 0;
}

frame_grabber::FrameGrabberConfig load_config(const common::Cli& cli) {
  frame_grabber::FrameGrabberConfig config =
      frame_grabber::load_frame_grabber_config(cli.get("config"));
  if (cli.has("source")) {
    const std::string s = cli.get("source");
    const auto colon = s.find(':');
    if (colon == std::string::npos) throw common::CliError("--source: expected TYPE:LOCATION");
    try {
      config.source.type = frame_grabber::parse_source_type(s.substr(0, colon));
    } catch (const std::invalid_argument& e) {
      throw common::CliError(std::string("--source: ") + e.what());
    }
    config.source.location = s.substr(colon + 1);
  }
  if (cli.has("rate")) config.rate_hz = cli.get_double("rate");
  if (config.rate_hz < 0.0) throw common::CliError("--rate must not be negative");
  config.source.rate_hz = config.rate_hz;
  return config;
}

struct Loop {
  const frame_grabber::FrameGrabberConfig& config;
  frame_grabber::FrameSource& source;
  runtime::Node& node;
  runtime::Writer<msgs::FramePubSubType>& writer;
  const runtime::ShutdownSignal& shutdown;
  long long count;
  frame_grabber::GrabStats* stats;

  int run();
  // A camera fault raised or cleared: said now, not at the next periodic sample.
  void report_health(frame_grabber::SourceHealthCounters& health);
};

void Loop::report_health(frame_grabber::SourceHealthCounters& health) {
  if (!health.update()) return;
  node.publish_diagnostics();
  if (health.fault()) {
    node.log().error("camera fault: %s", source.error().c_str());
  } else {
    node.log().info("camera frames again: %s", source.describe().c_str());
  }
}

int Loop::run() {
  common::Logger& log = node.log();
  auto& published = node.counter("grabber.published");
  auto& dropped = node.counter("grabber.dropped");
  auto& late = node.counter("grabber.late");
  auto& loan_failures = node.counter("grabber.loan_failures");
  std::optional<frame_grabber::SourceHealthCounters> health;
  if (const auto* h = source.health()) health.emplace(node, *h);
  node.start_diagnostics();
  // A camera paces itself (its AcquisitionFrameRate or its trigger): no slots.
  const bool paced =
      config.rate_hz > 0.0 && config.source.type != frame_grabber::SourceType::kAravis;
  const std::uint64_t period_ns = paced ? static_cast<std::uint64_t>(1e9 / config.rate_hz) : 1;
  // Used only when the middleware cannot lend a sample (no data-sharing).
  auto fallback = std::make_unique<msgs::Frame>();
  frame_grabber::SlotClock clock(common::monotonic_ns(), period_ns);
  if (stats != nullptr) stats->start(common::monotonic_ns());
  std::uint64_t sent = 0;
  bool ended = false;
  while (!shutdown.requested() && (count == 0 || static_cast<long long>(sent) < count)) {
    msgs::Frame* frame = writer.loan();
    const bool loaned = frame != nullptr;
    if (!loaned) {
      loan_failures.add();
      frame = fallback.get();
    }
    frame_grabber::FrameInfo info;
    const auto status = source.grab(std::span(frame->data()), info);
    if (status == frame_grabber::GrabStatus::kOk) {
      fill_header(info, info.exposure_us != 0 ? info.exposure_us : config.exposure_us, *frame);
      const std::uint64_t pub_ns = common::monotonic_ns();
      frame->trace().frame_pub_ns(pub_ns);
      const bool ok = loaned ? writer.publish_loan(frame) : writer.write(*frame);
      if (info.lost_before > 0) dropped.add(info.lost_before);
      if (ok) {
        published.add();
        ++sent;
        if (stats != nullptr) {
          stats->published(info.ready_ns, pub_ns);
          stats->clock_sample(frame->trace().exposure_ns(), info.camera_ns, common::monotonic_ns(),
                              realtime_ns());
        }
      } else {
        dropped.add();
      }
    } else {
      if (loaned) writer.discard_loan(frame);
      if (status == frame_grabber::GrabStatus::kEnd) {
        ended = true;
        if (config.stop_at_end) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        continue;
      }
      if (status == frame_grabber::GrabStatus::kError) {
        dropped.add();
        log.warn("%s", source.error().c_str());
      }
    }
    if (health) report_health(*health);
    if (paced) {
      const auto o = clock.finish(common::monotonic_ns());
      if (o.late) late.add();
      if (o.dropped > 0) dropped.add(o.dropped);
      common::sleep_until_ns(o.next_slot_ns);
    }
  }
  if (ended)
    log.info("%s ended after %llu frames", source.describe().c_str(),
             static_cast<unsigned long long>(sent));
  if (health) health->update();
  if (stats != nullptr) {
    const auto* h = source.health();
    stats->print(stdout, common::monotonic_ns(), h ? h->lost.load() : 0,
                 h ? h->incomplete.load() : 0, dropped.get());
  }
  node.publish_diagnostics();
  return 0;
}

}  // namespace

int frame_grabber::frame_grabber_component(int argc, char** argv,
                                           runtime::ShutdownSignal& shutdown) {
  common::Cli cli("tweezers-frame-grabber",
                  "Publishes camera/frame from a GigE Vision / USB3 Vision camera (Aravis), a "
                  "V4L2 camera, a video file or an image sequence.");
  runtime::add_node_options(cli, "frame_grabber", "config/services/frame_grabber.yaml");
  cli.option("source", "TYPE:LOCATION",
             "override the configured source, e.g. aravis:any, aravis:Basler-21234567, "
             "camera:0, video:clip.avi, images:dir/*.png")
      .option("rate", "HZ", "override rate_hz (0 = as fast as the source delivers)")
      .option("count", "N", "stop after N frames (0 = no limit)", "0")
      .flag("list",
            "list the GigE Vision / USB3 Vision cameras found (id, vendor, model, "
            "interface, address) and exit")
      .flag("stats",
            "at exit, print one JSON line: fps, CPU per frame, source-ready -> "
            "published latency p50/p99, lost and incomplete frames")
      .epilog(
          "Counters on system/diagnostics: grabber.published, grabber.dropped (source errors, "
          "skipped slots, failed writes, frames missing from a camera's frame ids), "
          "grabber.late, grabber.loan_failures; from a camera, grabber.camera_fault (1 while "
          "it is lost or silent; published at once), grabber.camera_faults, "
          "grabber.camera_reconnects, grabber.camera_reconnect_failures, "
          "grabber.camera_incomplete, grabber.camera_lost_frames, grabber.camera_timeouts.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("frame_grabber");
  return common::run_main(log, [&]() -> int {
    runtime::configure_logger(cli, log);
    if (cli.has("list")) return ::list_cameras();  // this file's, not frame_grabber::list_cameras
    const frame_grabber::FrameGrabberConfig config = load_config(cli);
    const long long count = cli.get_int("count");
    if (count < 0) throw common::CliError("--count must not be negative");

    auto source = frame_grabber::make_source(config.source);
    log.info("source: %s, %s", source->describe().c_str(),
             config.rate_hz > 0.0 ? (std::to_string(config.rate_hz) + " Hz").c_str()
                                  : "as fast as it delivers");
    runtime::Node node(runtime::node_options(cli), log);
    // The deadline offered on camera/frame is the runtime's, from --camera-rate, like
    // every reader's; publishing at another rate only shows up as deadline misses.
    const double camera_rate = node.options().deadlines.camera_rate_hz;
    if (config.rate_hz > 0.0 && camera_rate > 0.0 && std::abs(camera_rate - config.rate_hz) > 1e-6)
      log.warn(
          "publishing at %.1f Hz but --camera-rate is %.1f Hz: deadlines are derived from "
          "--camera-rate (give the same to every node)",
          config.rate_hz, camera_rate);
    auto writer =
        node.make_writer<msgs::FramePubSubType>(runtime::topics::kFrame, runtime::Role::kFrames);
    std::optional<frame_grabber::GrabStats> stats;
    if (cli.has("stats")) stats.emplace(count > 0 ? static_cast<std::size_t>(count) : 1U << 20);
    Loop loop{config, *source, node, writer, shutdown, count, stats ? &*stats : nullptr};
    return loop.run();
  });
}
