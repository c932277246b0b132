#pragma once
// Data files of the repository, found through TWEEZERS_SOURCE_DIR (set by
// tweezers_add_test) so the tests run from any working directory.
#include <cstdlib>
#include <string>

namespace tweezers::model::test {

inline std::string source_path(const std::string& relative) {
  const char* root = std::getenv("TWEEZERS_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/" + relative;
}

}  // namespace tweezers::model::test
