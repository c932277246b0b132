#include "common/yaml_keys.hpp"

#include <map>
#include <vector>

#include "common/config.hpp"

namespace tweezers::common {

namespace {

// yaml-cpp resolves an alias to the anchored node itself, so "x: &a [*a]" is a list that
// contains itself: walking it naively never ends (a stack overflow, found by fuzz_config).
// The walk keeps the chain of containers above the current node and refuses a node that is
// already on it; nodes reached twice through aliases (a DAG, not a cycle) are checked once.
// Legitimate nesting is also bounded, so the walk's stack stays small whatever the input.
constexpr int kMaxDepth = 64;

struct Walk {
  const std::string& file;
  std::vector<YAML::Node> chain;         // containers from the root to the current node
  std::vector<std::string> chain_paths;  // their paths
  std::vector<YAML::Node> done;          // containers already checked completely

  static bool contains(const std::vector<YAML::Node>& nodes, const YAML::Node& node) {
    for (const auto& n : nodes) {
      if (n.is(node)) return true;
    }
    return false;
  }

  static std::string shown(const std::string& path) {
    return path.empty() ? std::string("(top)") : path;
  }

  std::string where(const YAML::Node& node) const {
    return file + ":" + std::to_string(node.Mark().line + 1);
  }

  void check(const YAML::Node& node, const std::string& path) {
    if (!node.IsSequence() && !node.IsMap()) return;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      if (chain[i].is(node)) {
        throw ConfigError(where(node) + ": '" + shown(path) + "' refers back to '" +
                          shown(chain_paths[i]) +
                          "', which contains it (an alias of an enclosing anchor)");
      }
    }
    if (contains(done, node)) return;
    if (static_cast<int>(chain.size()) >= kMaxDepth) {
      throw ConfigError(where(node) + ": nesting deeper than " + std::to_string(kMaxDepth) +
                        " at line " + std::to_string(node.Mark().line + 1) + " ('" + shown(path) +
                        "')");
    }
    chain.push_back(node);
    chain_paths.push_back(path);
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        check(node[i], path + "[" + std::to_string(i) + "]");
      }
    } else {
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
        check(kv.second, full);
      }
    }
    chain.pop_back();
    chain_paths.pop_back();
    done.push_back(node);
  }
};

}  // namespace

void refuse_duplicate_keys(const YAML::Node& root, const std::string& file) {
  Walk walk{file, {}, {}, {}};
  walk.check(root, "");
}

}  // namespace tweezers::common
