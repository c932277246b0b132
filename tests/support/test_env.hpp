#pragma once
// Where a test finds the project and which DDS domain it uses: ctest sets
// TWEEZERS_SOURCE_DIR, TWEEZERS_BIN_DIR and (for DDS tests) TWEEZERS_TEST_DOMAIN
// (cmake/TweezersComponent.cmake); the defaults serve a test binary run by hand from the
// source tree.
#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace tweezers::test {

inline std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// A target may define TWEEZERS_SOURCE_DIR_FALLBACK (its source tree, at configure time).
#ifdef TWEEZERS_SOURCE_DIR_FALLBACK
inline constexpr const char* kSourceDirFallback = TWEEZERS_SOURCE_DIR_FALLBACK;
#else
inline constexpr const char* kSourceDirFallback = ".";
#endif

inline std::string source_dir() {
  return env_or("TWEEZERS_SOURCE_DIR", kSourceDirFallback);
}

inline std::string source_path(const std::string& path) {
  return source_dir() + "/" + path;
}

inline std::string bin_path(const std::string& name) {
  return env_or("TWEEZERS_BIN_DIR", "build/bin") + "/" + name;
}

// The test's own domain; the next id is its to use too. A value that is not an id in
// [0, 232] is refused, so a test never runs silently on domain 0.
inline int test_domain() {
  const std::string text = env_or("TWEEZERS_TEST_DOMAIN", "11");
  int id = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id < 0 || id > 232)
    throw std::runtime_error("TWEEZERS_TEST_DOMAIN='" + text + "' is not a DDS domain id");
  return id;
}

}  // namespace tweezers::test
