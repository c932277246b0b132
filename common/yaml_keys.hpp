#pragma once
// Duplicate keys in a YAML document, which yaml-cpp accepts and resolves to the first
// value: "gain: 45" then "gain: -1" would run with 45 and say nothing.
#include <yaml-cpp/yaml.h>

#include <string>

namespace tweezers::common {

// Throws ConfigError "FILE:LINE: key 'a.b' appears twice (first at line N)" for the first
// map key, at any depth (lists included), that repeats in its map. Also throws ConfigError
// for a list or map that contains itself through an alias ("x: &a [*a]") and for nesting
// deeper than 64 levels ("nesting deeper than 64 at line L").
void refuse_duplicate_keys(const YAML::Node& root, const std::string& file);

}  // namespace tweezers::common
