#pragma once
// Where a test finds the project and which DDS domain it uses: ctest sets
// TWEEZERS_SOURCE_DIR, TWEEZERS_BIN_DIR and (for DDS tests) TWEEZERS_TEST_DOMAIN
// (cmake/TweezersComponent.cmake); the defaults serve a test binary run by hand from the
// source tree.
#include <cstdlib>
#include <string>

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

// The test's own domain; its neighbours (+1, +2) are its to use too.
inline int test_domain() {
  return std::atoi(env_or("TWEEZERS_TEST_DOMAIN", "11").c_str());
}

}  // namespace tweezers::test
