#include "services/frame_grabber/aravis_session.hpp"

#include <arv.h>

#include "common/clock.hpp"
#include "services/frame_grabber/aravis_error.hpp"

namespace tweezers::frame_grabber {

namespace {

// A GigE camera on the loopback interface (the fake camera): Aravis's packet socket
// (PF_PACKET ring) sees nothing there, so the stream uses a plain UDP socket.
// (Casts spelled out: GLib's cast macros are C casts, which the warnings refuse.)
bool on_loopback(ArvCamera* camera) {
  if (!arv_camera_is_gv_device(camera)) return false;
  auto* device = reinterpret_cast<ArvGvDevice*>(arv_camera_get_device(camera));
  GSocketAddress* address = arv_gv_device_get_device_address(device);
  if (address == nullptr) return false;
  GInetAddress* ip =
      g_inet_socket_address_get_address(reinterpret_cast<GInetSocketAddress*>(address));
  return ip != nullptr && g_inet_address_get_is_loopback(ip);
}

void on_stream_event(void*, ArvStreamCallbackType type, ArvBuffer* buffer) {
  if (buffer == nullptr) return;
  auto* slot = static_cast<BufferSlot*>(const_cast<void*>(arv_buffer_get_user_data(buffer)));
  if (slot == nullptr) return;
  if (type == ARV_STREAM_CALLBACK_TYPE_BUFFER_DONE)
    slot->complete_ns.store(common::monotonic_ns(), std::memory_order_release);
}

void on_control_lost(ArvDevice*, gpointer flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true, std::memory_order_relaxed);
}

}  // namespace

std::unique_ptr<AravisSession> AravisSession::open(const SourceConfig& config) {
  std::unique_ptr<AravisSession> s(new AravisSession());
  const char* id = config.location == "any" ? nullptr : config.location.c_str();
  GError* error = nullptr;
  s->camera_ = arv_camera_new(id, &error);
  if (s->camera_ == nullptr) {
    throw SourceError("aravis camera " + (id ? "'" + config.location + "'" : std::string("(any)")) +
                      ": " + take_message(error, "not found") +
                      " (tweezers-frame-grabber --list shows the cameras)");
  }
  g_signal_connect_data(arv_camera_get_device(s->camera_), "control-lost",
                        reinterpret_cast<GCallback>(&on_control_lost), &s->control_lost_, nullptr,
                        GConnectFlags{});
  s->geometry_ = configure_camera(s->camera_, config);
  s->start_stream(config.aravis);
  return s;
}

void AravisSession::start_stream(const AravisSettings& settings) {
  const std::string& name = geometry_.id;
  if (geometry_.gige && on_loopback(camera_))
    arv_camera_gv_set_stream_options(camera_, ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
  GError* error = nullptr;
  stream_ = arv_camera_create_stream(camera_, &on_stream_event, nullptr, &error);
  if (stream_ == nullptr) throw_if(error, name, "cannot create the stream");
  if (stream_ == nullptr) throw SourceError("camera " + name + ": cannot create the stream");
  if (geometry_.gige) {
    if (settings.socket_buffer_bytes > 0) {
      g_object_set(stream_, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_FIXED,
                   "socket-buffer-size", static_cast<gint>(settings.socket_buffer_bytes), nullptr);
    } else {
      g_object_set(stream_, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
    }
  }
  const auto n = static_cast<std::size_t>(settings.buffers);
  memory_.assign(n * geometry_.payload, 0);
  slots_ = std::make_unique<BufferSlot[]>(n);
  for (std::size_t i = 0; i < n; ++i) {
    ArvBuffer* b = arv_buffer_new_full(geometry_.payload, memory_.data() + i * geometry_.payload,
                                       &slots_[i], nullptr);
    buffers_.push_back(b);
    // The stream holds its own reference while the buffer is queued.
    arv_stream_push_buffer(stream_, static_cast<ArvBuffer*>((g_object_ref)(b)));
  }
}

void AravisSession::start() {
  GError* error = nullptr;
  arv_camera_start_acquisition(camera_, &error);
  throw_if(error, geometry_.id, "AcquisitionStart");
  acquiring_ = true;
}

AravisSession::~AravisSession() {
  if (camera_ != nullptr && acquiring_) {
    GError* error = nullptr;
    arv_camera_stop_acquisition(camera_, &error);
    if (error != nullptr) g_error_free(error);
  }
  // The stream's thread ends with the stream; the buffers go after it (the stream drops
  // its references to the queued ones), the memory last.
  if (stream_ != nullptr) g_object_unref(stream_);
  for (ArvBuffer* b : buffers_) g_object_unref(b);
  if (camera_ != nullptr) g_object_unref(camera_);
}

ArvBuffer* AravisSession::pop(std::uint64_t timeout_us) noexcept {
  return arv_stream_timeout_pop_buffer(stream_, timeout_us);
}

void AravisSession::requeue(ArvBuffer* buffer) noexcept {
  // Cleared: a stamp the stream thread does not write for the next frame (it skips some)
  // must read as missing, not as the previous frame's.
  if (auto* slot = static_cast<BufferSlot*>(const_cast<void*>(arv_buffer_get_user_data(buffer)))) {
    slot->complete_ns.store(0, std::memory_order_relaxed);
  }
  arv_stream_push_buffer(stream_, buffer);
}

BufferStamps AravisSession::stamps(ArvBuffer* buffer) const noexcept {
  const auto* slot = static_cast<const BufferSlot*>(arv_buffer_get_user_data(buffer));
  if (slot == nullptr) return {};
  return {slot->complete_ns.load(std::memory_order_acquire)};
}

std::vector<CameraListing> list_cameras() {
  arv_update_device_list();
  std::vector<CameraListing> out;
  const unsigned n = arv_get_n_devices();
  const auto str = [](const char* s) { return std::string(s ? s : ""); };
  for (unsigned i = 0; i < n; ++i) {
    out.push_back({str(arv_get_device_id(i)), str(arv_get_device_vendor(i)),
                   str(arv_get_device_model(i)), str(arv_get_device_serial_nbr(i)),
                   str(arv_get_device_protocol(i)), str(arv_get_device_address(i))});
  }
  return out;
}

}  // namespace tweezers::frame_grabber
