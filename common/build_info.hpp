#pragma once
// What this executable was built from: shown by --version and written into every
// report's provenance (provenance.hpp). The values are fixed when the program is built
// (cmake/TweezersBuildInfo.cmake runs at every build).
#include <string>

namespace tweezers::common {

struct BuildInfo {
  std::string version;          // the project's version (CMakeLists.txt)
  std::string commit;           // git commit built, or "unknown" outside a git checkout
  bool dirty = false;           // the tree had uncommitted changes when built
  std::string fastdds_version;  // the Fast DDS the build found
  std::string compiler;         // "GNU 12.2.0"
  std::string build_type;       // "Release"
};

const BuildInfo& build_info();

// "tweezers-trials 0.1.0 (commit 0123abcd, dirty; Fast DDS 2.9.1; GNU 12.2.0 Release)"
std::string version_text(const std::string& program);

}  // namespace tweezers::common
