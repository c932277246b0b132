#pragma once
// GError -> SourceError, for the Aravis files only.
#include <glib.h>

#include <string>

#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

// The error's message (or fallback), and the error freed.
inline std::string take_message(GError*& error, const char* fallback) {
  std::string m = error != nullptr && error->message != nullptr ? error->message : fallback;
  if (error != nullptr) g_clear_error(&error);
  return m;
}

// Throws SourceError "camera NAME: WHAT: message" if error is set.
inline void throw_if(GError*& error, const std::string& camera, const std::string& what) {
  if (error == nullptr) return;
  throw SourceError("camera " + camera + ": " + what + ": " + take_message(error, "failed"));
}

}  // namespace tweezers::frame_grabber
