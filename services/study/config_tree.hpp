#pragma once
// A variant's copy of the configuration tree: config/launch/sim.yaml and everything it
// names, written under a new folder with the variant's overrides applied, so the real
// pipeline runs it through `tweezers-trials --launch`.
//
// The world and the servo's belief are separate files in the copy: the sim reads
// camera/world_camera.yaml and robot/world_tweezers.yaml, the servo camera/camera.yaml
// and robot/tweezers.yaml (identical until a variant overrides one side). Targets:
//   sim. servo. tracker. monitor.   services/<name>.yaml
//   scenario.                       every scenario of the study (scenarios/<name>.yaml)
//   camera. / world.camera. / belief.camera.   both camera files / the sim's / the servo's
//   tool. / world.tool. / belief.tool.         both tweezers.yaml / the sim's / the servo's
// A key must already exist in its file and keep its kind (scalar, list, map): the
// services refuse unknown keys, and a typo here would otherwise surface as a pipeline
// that does not start.
#include <string>
#include <vector>

#include "services/study/study_file.hpp"

namespace tweezers::study {

// Copies the tree whose launch file is `launch_file` (config/launch/sim.yaml: its root is
// two levels up) to `out_root`, applies the overrides and returns the copy's launch
// file. Throws common::ConfigError naming the override's FILE:LINE and key.
std::string write_config_tree(const std::string& launch_file, const std::string& out_root,
                              const std::vector<Override>& overrides,
                              const std::vector<std::string>& scenarios);

// The files (relative to the tree's root) an override key targets, and the key inside.
struct Target {
  std::vector<std::string> files;
  std::string key;
};
Target resolve_target(const Override& o, const std::vector<std::string>& scenarios);

// Sets `key` (a.b.c) in the YAML document `doc` to `value`; throws a ConfigError at `o`
// when the key is missing or changes kind. `file` names the document in the error.
void set_key(YAML::Node doc, const std::string& key, const YAML::Node& value, const Override& o,
             const std::string& file);

}  // namespace tweezers::study
