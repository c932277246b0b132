#pragma once
// A launch file given as text, for the launch-format tests: parsed as "test.yaml", or the
// error it raises ("no error" when it parses).
#include <string>

#include "common/config.hpp"
#include "common/launch_spec.hpp"

namespace tweezers::launch::testing {

inline LaunchSpec parse(const std::string& text) {
  return parse_launch(common::ConfigMap::load_string(text, "test.yaml"));
}

inline std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace tweezers::launch::testing
