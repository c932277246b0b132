#pragma once
// The aravis source as the rest of the grabber sees it, whether or not the build found
// Aravis (pkg-config aravis-0.8): without it, opening one or listing cameras says so.
#include <memory>
#include <string>
#include <vector>

#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

struct SourceConfig;

bool aravis_built() noexcept;

// Throws SourceError (naming the camera, and the feature, value and range refused).
std::unique_ptr<FrameSource> make_aravis_source(const SourceConfig& config);

struct CameraListing {
  std::string id, vendor, model, serial, interface, address;
};
// The cameras Aravis finds now: GigE Vision discovery on every interface, USB3 Vision.
// Throws SourceError when built without Aravis.
std::vector<CameraListing> list_cameras();

}  // namespace tweezers::frame_grabber
