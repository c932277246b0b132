#include "services/study/config_tree.hpp"

#include <filesystem>
#include <fstream>
#include <map>

#include "common/config.hpp"

namespace tweezers::study {

namespace fs = std::filesystem;
using common::ConfigError;

namespace {

const char* kind(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "a scalar";
}

void write_yaml(const fs::path& path, const YAML::Node& doc) {
  YAML::Emitter e;
  e << doc;
  std::ofstream f(path);
  f << "# Written by tweezers-study: a variant's copy, overrides applied.\n" << e.c_str() << "\n";
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

Target resolve_target(const Override& o, const std::vector<std::string>& scenarios) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kPrefixes = {
      {"sim.", {"services/sim.yaml"}},
      {"servo.", {"services/servo.yaml"}},
      {"tracker.", {"services/tracker.yaml"}},
      {"monitor.", {"services/monitor.yaml"}},
      {"world.camera.", {"camera/world_camera.yaml"}},
      {"belief.camera.", {"camera/camera.yaml"}},
      {"camera.", {"camera/world_camera.yaml", "camera/camera.yaml"}},
      {"world.tool.", {"robot/world_tweezers.yaml"}},
      {"belief.tool.", {"robot/tweezers.yaml"}},
      {"tool.", {"robot/world_tweezers.yaml", "robot/tweezers.yaml"}},
  };
  for (const auto& [prefix, files] : kPrefixes) {
    if (o.key.rfind(prefix, 0) == 0) return {files, o.key.substr(prefix.size())};
  }
  if (o.key.rfind("scenario.", 0) == 0) {
    Target t{{}, o.key.substr(9)};
    for (const auto& s : scenarios) t.files.push_back("scenarios/" + s + ".yaml");
    return t;
  }
  throw ConfigError(o.where + ": key '" + o.key +
                    "': the target must be one of sim, servo, tracker, monitor, scenario, camera, "
                    "world.camera, belief.camera, tool, world.tool, belief.tool");
}

void set_key(YAML::Node doc, const std::string& key, const YAML::Node& value, const Override& o,
             const std::string& file) {
  YAML::Node n;
  n.reset(doc);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!n.IsMap() || !n[part]) {
      throw ConfigError(o.where + ": key '" + o.key + "': " + file + " has no key '" +
                        key.substr(0, dot) + "'");
    }
    if (dot == std::string::npos) {
      const YAML::Node old = n[part];
      if (old.IsMap() != value.IsMap() || old.IsSequence() != value.IsSequence()) {
        throw ConfigError(o.where + ": key '" + o.key + "': " + file + "'s '" + key + "' is " +
                          kind(old) + ", the override " + kind(value));
      }
      n[part] = YAML::Clone(value);
      return;
    }
    YAML::Node next = n[part];
    n.reset(next);
    start = dot + 1;
  }
}

std::string write_config_tree(const std::string& launch_file, const std::string& out_root,
                              const std::vector<Override>& overrides,
                              const std::vector<std::string>& scenarios) {
  const fs::path launch = fs::absolute(launch_file);
  const fs::path src = launch.parent_path().parent_path();
  const fs::path dst = fs::absolute(out_root);
  std::error_code ec;
  fs::remove_all(dst, ec);
  fs::create_directories(dst);
  fs::copy(src, dst, fs::copy_options::recursive, ec);
  if (ec)
    throw std::runtime_error("cannot copy " + src.string() + " to " + dst.string() + ": " +
                             ec.message());
  std::map<std::string, YAML::Node> docs;
  const auto doc = [&](const std::string& rel) -> YAML::Node& {
    auto it = docs.find(rel);
    if (it == docs.end()) {
      const fs::path p = dst / rel;
      if (!fs::is_regular_file(p)) throw ConfigError(p.string() + ": no such file in the tree");
      it = docs.emplace(rel, YAML::LoadFile(p.string())).first;
    }
    return it->second;
  };
  // The world's own copies of the camera and the tool, so either side can be changed.
  fs::copy_file(dst / "camera/camera.yaml", dst / "camera/world_camera.yaml");
  fs::copy_file(dst / "robot/tweezers.yaml", dst / "robot/world_tweezers.yaml");
  YAML::Node& sim = doc("services/sim.yaml");
  sim["camera_yaml"] = "../camera/world_camera.yaml";
  sim["tweezers_yaml"] = "../robot/world_tweezers.yaml";
  for (const auto& o : overrides) {
    const Target t = resolve_target(o, scenarios);
    for (const auto& file : t.files) set_key(doc(file), t.key, o.value, o, file);
  }
  for (const auto& [rel, d] : docs) write_yaml(dst / rel, d);
  return (dst / fs::relative(launch, src)).string();
}

}  // namespace tweezers::study
