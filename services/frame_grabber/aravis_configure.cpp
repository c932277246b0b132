// Setting a camera up from the grabber's configuration: every GenICam feature is checked
// against the range or the choices the camera itself gives, and refused naming it.
#include <arv.h>

#include <algorithm>
#include <cmath>

#include "services/frame_grabber/aravis_error.hpp"
#include "services/frame_grabber/aravis_session.hpp"

namespace tweezers::frame_grabber {

namespace {

constexpr int kFrameMaxWidth = 1280;  // camera/frame's data array (idl/tweezers.idl)
constexpr int kFrameMaxHeight = 1024;

struct Camera {
  ArvCamera* cam;
  std::string name;

  bool has(const char* feature) const {
    GError* e = nullptr;
    const bool yes = arv_camera_is_feature_available(cam, feature, &e);
    take_message(e, "");
    return yes;
  }
  std::vector<std::string> choices(const char* feature) const {
    GError* e = nullptr;
    guint n = 0;
    const char** values = arv_camera_dup_available_enumerations_as_strings(cam, feature, &n, &e);
    throw_if(e, name, std::string("reading ") + feature + "'s choices");
    std::vector<std::string> out;
    for (guint i = 0; i < n; ++i) out.emplace_back(values[i]);
    g_free(values);
    return out;
  }
  void set_choice(const char* feature, const std::string& value) const {
    check_choice(name, feature, value, choices(feature));
    GError* e = nullptr;
    arv_camera_set_string(cam, feature, value.c_str(), &e);
    throw_if(e, name, std::string("setting ") + feature + " to " + value);
  }
  IntegerRange bounds(void (*get)(ArvCamera*, gint*, gint*, GError**),
                      gint (*increment)(ArvCamera*, GError**), const char* feature) const {
    GError* e = nullptr;
    gint lo = 0, hi = 0;
    get(cam, &lo, &hi, &e);
    throw_if(e, name, std::string("reading ") + feature + "'s range");
    gint inc = increment != nullptr ? increment(cam, &e) : 1;
    take_message(e, "");
    return {lo, hi, std::max<gint>(inc, 1)};
  }
};

// Offsets first to 0 (an offset's range depends on the size), then the size, then the
// offsets, each checked against the range the camera gives at that moment.
void set_roi(const Camera& c, const Roi& roi, CameraGeometry& g) {
  GError* e = nullptr;
  arv_camera_get_sensor_size(c.cam, &g.sensor_width, &g.sensor_height, &e);
  throw_if(e, c.name, "reading SensorWidth/SensorHeight");
  if (c.has("OffsetX")) arv_camera_set_integer(c.cam, "OffsetX", 0, &e);
  take_message(e, "");
  if (c.has("OffsetY")) arv_camera_set_integer(c.cam, "OffsetY", 0, &e);
  take_message(e, "");
  const int width = roi.width > 0 ? roi.width : g.sensor_width - roi.x;
  const int height = roi.height > 0 ? roi.height : g.sensor_height - roi.y;
  if (width > kFrameMaxWidth || height > kFrameMaxHeight) {
    throw SourceError("camera " + c.name + ": an image of " + std::to_string(width) + "x" +
                      std::to_string(height) + " does not fit camera/frame (" +
                      std::to_string(kFrameMaxWidth) + "x" + std::to_string(kFrameMaxHeight) +
                      "): set roi.width and roi.height");
  }
  check_integer(c.name, "Width", width,
                c.bounds(&arv_camera_get_width_bounds, &arv_camera_get_width_increment, "Width"));
  arv_camera_set_integer(c.cam, "Width", width, &e);
  throw_if(e, c.name, "setting Width");
  check_integer(
      c.name, "Height", height,
      c.bounds(&arv_camera_get_height_bounds, &arv_camera_get_height_increment, "Height"));
  arv_camera_set_integer(c.cam, "Height", height, &e);
  throw_if(e, c.name, "setting Height");
  if (roi.x > 0 || roi.y > 0) {
    check_integer(
        c.name, "OffsetX", roi.x,
        c.bounds(&arv_camera_get_x_offset_bounds, &arv_camera_get_x_offset_increment, "OffsetX"));
    check_integer(
        c.name, "OffsetY", roi.y,
        c.bounds(&arv_camera_get_y_offset_bounds, &arv_camera_get_y_offset_increment, "OffsetY"));
    // The offsets' ranges above may not account for the size (the fake camera's do not).
    if (roi.x + width > g.sensor_width || roi.y + height > g.sensor_height)
      throw SourceError("camera " + c.name + ": the ROI leaves the " +
                        std::to_string(g.sensor_width) + "x" + std::to_string(g.sensor_height) +
                        " sensor");
    arv_camera_set_region(c.cam, roi.x, roi.y, width, height, &e);
    throw_if(e, c.name, "setting OffsetX/OffsetY");
  }
  arv_camera_get_region(c.cam, &g.x, &g.y, &g.width, &g.height, &e);
  throw_if(e, c.name, "reading the ROI back");
}

void set_timing(const Camera& c, const SourceConfig& config, CameraGeometry& g) {
  GError* e = nullptr;
  const char* exposure = c.has("ExposureTime") ? "ExposureTime" : "ExposureTimeAbs";
  if (config.exposure_us > 0) {
    double lo = 0, hi = 0;
    arv_camera_get_exposure_time_bounds(c.cam, &lo, &hi, &e);
    throw_if(e, c.name, std::string("reading ") + exposure + "'s range");
    check_float(c.name, exposure, config.exposure_us, lo, hi);
    if (arv_camera_is_exposure_auto_available(c.cam, &e)) {
      arv_camera_set_exposure_time_auto(c.cam, ARV_AUTO_OFF, &e);
      take_message(e, "");
    }
    take_message(e, "");
    arv_camera_set_exposure_time(c.cam, config.exposure_us, &e);
    throw_if(e, c.name, std::string("setting ") + exposure);
  }
  g.exposure_us = static_cast<std::uint32_t>(std::lround(arv_camera_get_exposure_time(c.cam, &e)));
  take_message(e, "");
  // Setting the frame rate may turn the FrameStart trigger off on some vendors' cameras,
  // so the trigger comes after it.
  if (config.rate_hz > 0.0 && config.aravis.trigger_mode == "Off") {
    double lo = 0, hi = 0;
    arv_camera_get_frame_rate_bounds(c.cam, &lo, &hi, &e);
    throw_if(e, c.name, "reading AcquisitionFrameRate's range");
    check_float(c.name, "AcquisitionFrameRate", config.rate_hz, lo, hi);
    arv_camera_set_frame_rate(c.cam, config.rate_hz, &e);
    throw_if(e, c.name, "setting AcquisitionFrameRate");
  }
  if (c.has("TriggerSelector") && c.has("TriggerMode")) {
    const auto selectors = c.choices("TriggerSelector");
    if (std::find(selectors.begin(), selectors.end(), "FrameStart") != selectors.end())
      c.set_choice("TriggerSelector", "FrameStart");
  }
  if (c.has("TriggerMode"))
    c.set_choice("TriggerMode", config.aravis.trigger_mode);
  else if (config.aravis.trigger_mode == "On")
    throw SourceError("camera " + c.name +
                      ": TriggerMode On asked for, the camera has no TriggerMode");
  if (!config.aravis.trigger_source.empty())
    c.set_choice("TriggerSource", config.aravis.trigger_source);
  g.trigger = config.aravis.trigger_mode == "On";
}

// GigE Vision transport: packet size and inter-packet delay (the stream channel's
// GevSCPSPacketSize and GevSCPD).
void set_transport(const Camera& c, const AravisSettings& s, CameraGeometry& g) {
  GError* e = nullptr;
  if (!g.gige) {
    if (s.packet_size > 0 || s.packet_delay_ns > 0)
      throw SourceError("camera " + c.name +
                        ": packet_size and packet_delay_ns apply to GigE "
                        "Vision cameras only");
    return;
  }
  if (s.packet_size > 0) {
    // A camera that does not publish the feature's range (the fake camera) gets the
    // range of a jumbo-frame link.
    IntegerRange r{576, 9000, 1};
    if (c.has("GevSCPSPacketSize")) {
      gint64 lo = 0, hi = 0;
      arv_camera_get_integer_bounds(c.cam, "GevSCPSPacketSize", &lo, &hi, &e);
      throw_if(e, c.name, "reading GevSCPSPacketSize's range");
      r = {lo, hi, 1};
    }
    check_integer(c.name, "GevSCPSPacketSize", s.packet_size, r);
    arv_camera_gv_set_packet_size(c.cam, static_cast<gint>(s.packet_size), &e);
    throw_if(e, c.name, "setting GevSCPSPacketSize");
  } else {
    arv_camera_gv_auto_packet_size(c.cam, &e);
    throw_if(e, c.name, "negotiating the packet size");
  }
  if (s.packet_delay_ns > 0) {
    if (c.has("GevSCPD")) {
      gint64 lo = 0, hi = 0;
      arv_camera_get_integer_bounds(c.cam, "GevSCPD", &lo, &hi, &e);
      throw_if(e, c.name, "reading GevSCPD's range");
      const guint64 hz = arv_gv_device_get_timestamp_tick_frequency(
          reinterpret_cast<ArvGvDevice*>(arv_camera_get_device(c.cam)), &e);
      take_message(e, "");
      if (hz > 0) {
        const double ns_per_tick = 1e9 / static_cast<double>(hz);
        check_integer(c.name, "GevSCPD (ns)", s.packet_delay_ns,
                      {static_cast<std::int64_t>(std::ceil(lo * ns_per_tick)),
                       static_cast<std::int64_t>(hi * ns_per_tick), 1});
      }
    }
    arv_camera_gv_set_packet_delay(c.cam, s.packet_delay_ns, &e);
    throw_if(e, c.name, "setting GevSCPD");
  }
}

}  // namespace

CameraGeometry configure_camera(ArvCamera* camera, const SourceConfig& config) {
  GError* e = nullptr;
  CameraGeometry g;
  // The id --list shows (vendor-model-serial), as arv_camera_get_device_id gives the
  // serial only.
  if (config.location != "any") {
    g.id = config.location;
  } else {
    const auto text = [&](const char* (*get)(ArvCamera*, GError**)) {
      const char* s = get(camera, &e);
      take_message(e, "");
      return std::string(s != nullptr ? s : "?");
    };
    g.id = text(&arv_camera_get_vendor_name);
    g.id.push_back('-');
    g.id.append(text(&arv_camera_get_model_name));
    g.id.push_back('-');
    g.id.append(text(&arv_camera_get_device_serial_number));
  }
  Camera c{camera, g.id};
  g.gige = arv_camera_is_gv_device(camera);
  if (c.has("AcquisitionMode")) c.set_choice("AcquisitionMode", "Continuous");
  c.set_choice("PixelFormat", config.aravis.pixel_format);
  g.depth = pixel_depth(config.aravis.pixel_format);
  set_roi(c, config.roi, g);
  set_timing(c, config, g);
  set_transport(c, config.aravis, g);
  g.payload = arv_camera_get_payload(camera, &e);
  throw_if(e, c.name, "reading PayloadSize");
  const std::size_t bytes_per_pixel = g.depth == PixelDepth::k8 ? 1 : 2;
  const auto image = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  if (g.payload < image * bytes_per_pixel)
    throw SourceError("camera " + c.name + ": PayloadSize " + std::to_string(g.payload) +
                      " is smaller than a " + std::to_string(g.width) + "x" +
                      std::to_string(g.height) + " " + config.aravis.pixel_format + " image");
  return g;
}

}  // namespace tweezers::frame_grabber
