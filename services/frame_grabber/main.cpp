// tweezers-frame-grabber: a camera, a video or an image sequence -> camera/frame, by loan
// (zero copy), at the configured rate or as fast as the source delivers.
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <span>
#include <thread>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "services/frame_grabber/config.hpp"
#include "services/frame_grabber/opencv_sources.hpp"
#include "services/frame_grabber/publisher.hpp"
#include "services/runtime/node.hpp"
#include "services/runtime/options.hpp"
#include "services/runtime/role.hpp"
#include "services/runtime/shutdown.hpp"

using namespace tweezers;

namespace {

void fill_header(const frame_grabber::FrameInfo& info, std::uint64_t seq, std::uint32_t exposure_us,
                 msgs::Frame& f) {
  f.trace(msgs::Trace{});
  f.trace().frame_seq(seq);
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

}  // namespace

int main(int argc, char** argv) {
  runtime::ShutdownSignal shutdown;
  common::Cli cli("tweezers-frame-grabber",
                  "Publishes camera/frame from a V4L2 camera, a video file or an image sequence.");
  runtime::add_node_options(cli, "frame_grabber", "config/services/frame_grabber.yaml");
  cli.option("source", "TYPE:LOCATION",
             "override the configured source, e.g. camera:0, video:clip.avi, images:dir/*.png")
      .option("rate", "HZ", "override rate_hz (0 = as fast as the source delivers)")
      .option("count", "N", "stop after N frames (0 = no limit)", "0")
      .epilog(
          "Counters on system/diagnostics: grabber.published, grabber.dropped (source errors, "
          "skipped slots, failed writes), grabber.late, grabber.loan_failures.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("frame_grabber");
  try {
    runtime::configure_logger(cli, log);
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
    const long long count = cli.get_int("count");
    if (count < 0) throw common::CliError("--count must not be negative");

    auto source = frame_grabber::make_source(config.source);
    log.info("source: %s, %s", source->describe().c_str(),
             config.rate_hz > 0.0 ? (std::to_string(config.rate_hz) + " Hz").c_str()
                                  : "as fast as it delivers");
    runtime::Node node(runtime::node_options(cli), log);
    const std::uint64_t period_ns =
        config.rate_hz > 0.0 ? static_cast<std::uint64_t>(1e9 / config.rate_hz) : 0;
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
    auto& published = node.counter("grabber.published");
    auto& dropped = node.counter("grabber.dropped");
    auto& late = node.counter("grabber.late");
    auto& loan_failures = node.counter("grabber.loan_failures");
    node.start_diagnostics();

    // Used only when the middleware cannot lend a sample (no data-sharing).
    auto fallback = std::make_unique<msgs::Frame>();
    frame_grabber::SlotClock clock(common::monotonic_ns(), period_ns > 0 ? period_ns : 1);
    std::uint64_t seq = 0;
    bool ended = false;
    while (!shutdown.requested() && (count == 0 || static_cast<long long>(seq) < count)) {
      msgs::Frame* frame = writer.loan();
      const bool loaned = frame != nullptr;
      if (!loaned) {
        loan_failures.add();
        frame = fallback.get();
      }
      frame_grabber::FrameInfo info;
      const auto status = source->grab(std::span(frame->data()), info);
      if (status == frame_grabber::GrabStatus::kOk) {
        fill_header(info, seq, config.exposure_us, *frame);
        frame->trace().frame_pub_ns(common::monotonic_ns());
        const bool ok = loaned ? writer.publish_loan(frame) : writer.write(*frame);
        if (ok) {
          published.add();
          ++seq;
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
        dropped.add();
        log.warn("%s", source->error().c_str());
      }
      if (period_ns > 0) {
        const auto o = clock.finish(common::monotonic_ns());
        if (o.late) late.add();
        if (o.dropped > 0) dropped.add(o.dropped);
        common::sleep_until_ns(o.next_slot_ns);
      }
    }
    if (ended)
      log.info("%s ended after %llu frames", source->describe().c_str(),
               static_cast<unsigned long long>(seq));
    node.publish_diagnostics();
    return 0;
  } catch (const common::CliError& e) {
    log.error("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 1;
  }
}
