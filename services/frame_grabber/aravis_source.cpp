#include "services/frame_grabber/aravis_source.hpp"

#include <arv.h>

#include <algorithm>
#include <ctime>
#include <thread>

#include "common/clock.hpp"

namespace tweezers::frame_grabber {

namespace {

constexpr std::uint64_t kMs = 1'000'000ULL;
constexpr std::uint64_t kFirstFrameNs = 1000 * kMs;

std::uint64_t realtime_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

// One deadline: camera/frame's is three frame periods (runtime/deadlines.hpp).
std::uint64_t timeout_for(const SourceConfig& c) {
  if (c.aravis.timeout_ms > 0.0) return static_cast<std::uint64_t>(c.aravis.timeout_ms * 1e6);
  if (c.rate_hz > 0.0) return static_cast<std::uint64_t>(3e9 / c.rate_hz);
  return 100 * kMs;
}

const char* status_name(ArvBufferStatus s) {
  switch (s) {
    case ARV_BUFFER_STATUS_MISSING_PACKETS:
      return "missing packets";
    case ARV_BUFFER_STATUS_TIMEOUT:
      return "timeout (packets not resent in time)";
    case ARV_BUFFER_STATUS_SIZE_MISMATCH:
      return "size mismatch";
    case ARV_BUFFER_STATUS_FILLING:
      return "still filling";
    case ARV_BUFFER_STATUS_ABORTED:
      return "aborted";
    default:
      return "not complete";
  }
}

}  // namespace

AravisSource::AravisSource(SourceConfig config)
    : config_(std::move(config)),
      ids_(true),
      timeout_ns_(timeout_for(config_)),
      stall_reconnect_ns_(static_cast<std::uint64_t>(config_.aravis.stall_reconnect_ms * 1e6)),
      backoff_ns_(static_cast<std::uint64_t>(config_.aravis.reconnect_initial_ms * 1e6)) {
  session_ = AravisSession::open(config_);
  geometry_ = session_->geometry();
  ids_ = FrameIdTracker(geometry_.gige);
}

AravisSource::~AravisSource() {
  session_.reset();
  for (auto& t : reapers_)
    if (t.joinable()) t.join();
}

std::string AravisSource::describe() const {
  const CameraGeometry& g = geometry_;
  return "aravis camera " + g.id + " (" + (g.gige ? "GigE Vision" : "USB3 Vision") + ", " +
         std::to_string(g.width) + "x" + std::to_string(g.height) + "+" + std::to_string(g.x) +
         "+" + std::to_string(g.y) + " of " + std::to_string(g.sensor_width) + "x" +
         std::to_string(g.sensor_height) + ", " + config_.aravis.pixel_format + ", exposure " +
         std::to_string(g.exposure_us) + " us, " + std::to_string(config_.aravis.buffers) +
         " buffers)";
}

GrabStatus AravisSource::grab(std::span<std::uint8_t> out, FrameInfo& info) {
  if (!session_ && !reconnect()) return GrabStatus::kNone;
  if (!started_) {
    try {
      session_->start();
    } catch (const SourceError& e) {
      error_ = e.what();
      drop_session(common::monotonic_ns(), "did not start");
      return GrabStatus::kError;
    }
    started_ = true;
    first_frame_ = true;
    last_frame_ns_ = common::monotonic_ns();
  }
  ArvBuffer* buffer = session_->pop(timeout_ns_ / 1000U);
  if (buffer == nullptr) return on_timeout(common::monotonic_ns());
  const GrabStatus status = deliver(buffer, out, info);
  session_->requeue(buffer);
  return status;
}

GrabStatus AravisSource::deliver(ArvBuffer* buffer, std::span<std::uint8_t> out, FrameInfo& info) {
  const ArvBufferStatus status = arv_buffer_get_status(buffer);
  if (status != ARV_BUFFER_STATUS_SUCCESS) {
    health_.incomplete.fetch_add(1, std::memory_order_relaxed);
    error_ = "camera " + geometry_.id + ": incomplete buffer (" + status_name(status) + ")";
    return GrabStatus::kNone;
  }
  const CameraGeometry& g = geometry_;
  std::size_t size = 0;
  const auto* data = static_cast<const std::uint8_t*>(arv_buffer_get_data(buffer, &size));
  if (arv_buffer_get_image_width(buffer) != g.width ||
      arv_buffer_get_image_height(buffer) != g.height ||
      !copy_mono(data, size, g.depth, g.width, g.height, out.data(), out.size())) {
    health_.incomplete.fetch_add(1, std::memory_order_relaxed);
    error_ = "camera " + g.id + ": a buffer of another size than " + std::to_string(g.width) + "x" +
             std::to_string(g.height) + " (or too small a frame buffer)";
    return GrabStatus::kError;
  }
  const BufferStamps stamps = session_->stamps(buffer);
  const std::uint64_t camera_ns = arv_buffer_get_timestamp(buffer);
  const std::uint64_t now = common::monotonic_ns();
  // The host's stamp of the frame's arrival is Aravis's own, in the buffer with the
  // camera's (CLOCK_REALTIME, moved to the time base here): the stream callback's
  // stamps are not written for every frame, and one left from an earlier fill of the
  // buffer would set the clock's minimum wrong.
  std::uint64_t arrived = now;
  if (const std::uint64_t system_ns = arv_buffer_get_system_timestamp(buffer); system_ns != 0) {
    const std::uint64_t realtime = realtime_ns();
    if (system_ns <= realtime && realtime - system_ns < now) arrived = now - (realtime - system_ns);
  }
  std::uint64_t end_ns = arrived;
  if (camera_ns != 0) {
    clock_.observe(camera_ns, arrived);
    // The camera stamped before it sent: a mapping past the arrival is its error.
    end_ns = std::min(clock_.to_host(camera_ns), arrived);
    if (!config_.aravis.stamp_at_exposure_end) end_ns += std::uint64_t{g.exposure_us} * 1000U;
  }
  // Completion as the stream callback stamped it, when that stamp is this frame's.
  const bool complete_valid = stamps.complete_ns >= arrived && stamps.complete_ns <= now;
  const FrameIdTracker::Step step = ids_.next(arv_buffer_get_frame_id(buffer));
  health_.lost.fetch_add(step.lost, std::memory_order_relaxed);
  info = FrameInfo{};
  info.width = g.width;
  info.height = g.height;
  info.roi_x = g.x;
  info.roi_y = g.y;
  info.sensor_width = g.sensor_width;
  info.sensor_height = g.sensor_height;
  info.capture_ns = end_ns;
  info.index = index_++;
  info.seq = step.seq;
  info.lost_before = step.lost;
  info.exposure_us = g.exposure_us;
  info.ready_ns = complete_valid ? stamps.complete_ns : now;
  info.camera_ns = camera_ns;
  last_frame_ns_ = now;
  first_frame_ = false;
  if (health_.fault.load(std::memory_order_relaxed) != 0) set_fault(false, now);
  return GrabStatus::kOk;
}

GrabStatus AravisSource::on_timeout(std::uint64_t now_ns) {
  health_.timeouts.fetch_add(1, std::memory_order_relaxed);
  const bool lost = session_->control_lost();
  // A session's first frame may take longer (the camera's first exposure and readout).
  const std::uint64_t allowed = first_frame_ ? std::max(timeout_ns_, kFirstFrameNs) : timeout_ns_;
  const bool silent = !geometry_.trigger && now_ns - last_frame_ns_ >= allowed;
  if ((lost || silent) && health_.fault.load(std::memory_order_relaxed) == 0) {
    error_ = "camera " + geometry_.id +
             (lost ? ": control channel lost"
                   : ": no frame for " + std::to_string((now_ns - last_frame_ns_) / kMs) + " ms");
    set_fault(true, now_ns);
  }
  if (lost || (silent && now_ns - fault_since_ns_ >= stall_reconnect_ns_))
    drop_session(now_ns, lost ? "control channel lost" : "silent");
  return GrabStatus::kNone;
}

void AravisSource::set_fault(bool on, std::uint64_t now_ns) {
  health_.fault.store(on ? 1 : 0, std::memory_order_relaxed);
  if (on) {
    health_.faults.fetch_add(1, std::memory_order_relaxed);
    fault_since_ns_ = now_ns;
  }
}

void AravisSource::drop_session(std::uint64_t now_ns, const std::string& why) {
  error_ = "camera " + geometry_.id + " " + why + ": reopening it";
  reapers_.emplace_back([s = std::move(session_)]() mutable { s.reset(); });
  started_ = false;
  next_attempt_ns_ = now_ns + backoff_ns_;
}

bool AravisSource::reconnect() {
  const std::uint64_t now = common::monotonic_ns();
  if (now < next_attempt_ns_) {
    // Wait at most one timeout, so the caller still checks for shutdown that often.
    common::sleep_until_ns(std::min(next_attempt_ns_, now + timeout_ns_));
    return false;
  }
  try {
    auto s = AravisSession::open(config_);
    session_ = std::move(s);
    geometry_ = session_->geometry();
    health_.reconnects.fetch_add(1, std::memory_order_relaxed);
    backoff_ns_ = static_cast<std::uint64_t>(config_.aravis.reconnect_initial_ms * 1e6);
    ids_.rebase();
    clock_.reset();
    error_ = "camera " + geometry_.id + " reopened";
    return true;
  } catch (const SourceError& e) {
    health_.reconnect_failures.fetch_add(1, std::memory_order_relaxed);
    error_ = e.what();
    const auto max_ns = static_cast<std::uint64_t>(config_.aravis.reconnect_max_ms * 1e6);
    next_attempt_ns_ = common::monotonic_ns() + backoff_ns_;
    backoff_ns_ = std::min(2 * backoff_ns_, max_ns);
    return false;
  }
}

}  // namespace tweezers::frame_grabber
