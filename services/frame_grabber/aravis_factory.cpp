#include "services/frame_grabber/aravis_factory.hpp"

#include "services/frame_grabber/config.hpp"
#ifdef TWEEZERS_HAVE_ARAVIS
#include "services/frame_grabber/aravis_source.hpp"
#endif

namespace tweezers::frame_grabber {

#ifdef TWEEZERS_HAVE_ARAVIS
bool aravis_built() noexcept {
  return true;
}

std::unique_ptr<FrameSource> make_aravis_source(const SourceConfig& config) {
  return std::make_unique<AravisSource>(config);
}
#else
namespace {
constexpr const char* kMissing =
    "this tweezers-frame-grabber was built without Aravis (install libaravis-dev, "
    "libusb-1.0-0-dev: scripts/setup.sh, then rebuild)";
}

bool aravis_built() noexcept {
  return false;
}

std::unique_ptr<FrameSource> make_aravis_source(const SourceConfig&) {
  throw SourceError(kMissing);
}

std::vector<CameraListing> list_cameras() {
  throw SourceError(kMissing);
}
#endif

}  // namespace tweezers::frame_grabber
