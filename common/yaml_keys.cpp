#include "common/yaml_keys.hpp"

#include <map>

#include "common/config.hpp"

namespace tweezers::common {

namespace {

void check(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      check(node[i], file, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    const std::string full = path.empty() ? key : path + "." + key;
    if (kv.first.IsScalar()) {
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(key, line);
      if (!fresh) {
        throw ConfigError(file + ":" + std::to_string(line) + ": key '" + full +
                          "' appears twice (first at line " + std::to_string(it->second) + ")");
      }
    }
    check(kv.second, file, full);
  }
}

}  // namespace

void refuse_duplicate_keys(const YAML::Node& root, const std::string& file) {
  check(root, file, "");
}

}  // namespace tweezers::common
