#pragma once
// The dashboard's page, script and style, built into the binary from
// services/monitor/web/ (cmake/embed_assets.cmake): the page needs nothing from the
// internet nor any file at run time.
#include <span>
#include <string_view>

namespace tweezers::monitor {

struct WebAsset {
  std::string_view path;  // the URL path it is served at
  std::string_view content_type;
  std::string_view body;
};

std::span<const WebAsset> web_assets() noexcept;

}  // namespace tweezers::monitor
