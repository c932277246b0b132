#include "common/config.hpp"

#include "common/file_check.hpp"
#include "common/yaml_keys.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace tweezers::common {

struct ConfigMap::State {
  std::string file;
  std::string path;  // dotted key path of this map from the root, "" at the root
  YAML::Node node;
  mutable std::set<std::string> used;
  mutable std::vector<std::shared_ptr<State>> children;
};

namespace {

std::string line_of(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

std::string format_bound(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

ConfigMap::ConfigMap(std::shared_ptr<State> state) : state_(std::move(state)) {}

ConfigMap ConfigMap::load_string(const std::string& text, const std::string& name) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) throw ConfigError(line_of(name, node) + ": the file must be a YAML map");
  refuse_duplicate_keys(node, name);
  auto state = std::make_shared<State>();
  state->file = name;
  state->node = node;
  return ConfigMap(state);
}

ConfigMap ConfigMap::load_file(const std::string& path) {
  if (const std::string why = not_a_file_reason(path); !why.empty()) {
    throw ConfigError(path + ": cannot read configuration: " + why);
  }
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read configuration file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) throw ConfigError(line_of(path, node) + ": the file must be a YAML map");
  refuse_duplicate_keys(node, path);
  auto state = std::make_shared<State>();
  state->file = path;
  state->node = node;
  return ConfigMap(state);
}

const std::string& ConfigMap::file() const {
  return state_->file;
}

std::string ConfigMap::directory() const {
  return std::filesystem::path(state_->file).parent_path().string();
}

std::string ConfigMap::full_key(const std::string& key) const {
  return state_->path.empty() ? key : state_->path + "." + key;
}

std::string ConfigMap::where(const std::string& key) const {
  if (!key.empty()) {
    const YAML::Node n = state_->node[key];
    if (n.IsDefined()) return line_of(state_->file, n);
  }
  return line_of(state_->file, state_->node);
}

void ConfigMap::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(key) + ": key '" + full_key(key) + "': " + what);
}

bool ConfigMap::has(const std::string& key) const {
  return state_->node[key].IsDefined() && !state_->node[key].IsNull();
}

YAML::Node ConfigMap::child(const std::string& key) const {
  state_->used.insert(key);
  const YAML::Node n = state_->node[key];
  if (!n.IsDefined() || n.IsNull()) {
    throw ConfigError(line_of(state_->file, state_->node) + ": key '" + full_key(key) +
                      "': required key is missing");
  }
  return n;
}

void ConfigMap::check_bounds(const std::string& key, double value, const Bounds& b) const {
  const bool low = b.min_exclusive ? value <= b.min : value < b.min;
  const bool high = b.max_exclusive ? value >= b.max : value > b.max;
  if (low || high) {
    std::string range = std::string(b.min_exclusive ? "(" : "[") + format_bound(b.min) + ", " +
                        format_bound(b.max) + (b.max_exclusive ? ")" : "]");
    fail(key, "value " + format_bound(value) + " is out of range " + range);
  }
}

double ConfigMap::number(const std::string& key, Bounds bounds) const {
  const YAML::Node n = child(key);
  double value = 0.0;
  if (!n.IsScalar())
    fail(key, "expected a number, found a " + std::string(n.IsMap() ? "map" : "list"));
  try {
    value = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, found '" + n.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number, found '" + n.Scalar() + "'");
  check_bounds(key, value, bounds);
  return value;
}

double ConfigMap::number_or(const std::string& key, double fallback, Bounds bounds) const {
  state_->used.insert(key);
  return has(key) ? number(key, bounds) : fallback;
}

long long ConfigMap::integer(const std::string& key, Bounds bounds) const {
  const YAML::Node n = child(key);
  long long value = 0;
  if (!n.IsScalar()) fail(key, "expected an integer");
  try {
    value = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer, found '" + n.Scalar() + "'");
  }
  check_bounds(key, static_cast<double>(value), bounds);
  return value;
}

long long ConfigMap::integer_or(const std::string& key, long long fallback, Bounds bounds) const {
  state_->used.insert(key);
  return has(key) ? integer(key, bounds) : fallback;
}

bool ConfigMap::boolean(const std::string& key) const {
  const YAML::Node n = child(key);
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key,
       "expected true or false, found '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
}

bool ConfigMap::boolean_or(const std::string& key, bool fallback) const {
  state_->used.insert(key);
  return has(key) ? boolean(key) : fallback;
}

std::string ConfigMap::string(const std::string& key) const {
  const YAML::Node n = child(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string ConfigMap::string_or(const std::string& key, const std::string& fallback) const {
  state_->used.insert(key);
  return has(key) ? string(key) : fallback;
}

std::string ConfigMap::choice(const std::string& key,
                              const std::vector<std::string>& choices) const {
  const std::string value = string(key);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "'" + value + "' is not one of: " + list);
}

std::string ConfigMap::choice_or(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& choices) const {
  state_->used.insert(key);
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> ConfigMap::numbers(const std::string& key, std::size_t size,
                                       Bounds bounds) const {
  const YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  if (size != 0 && n.size() != size) {
    fail(key, "expected " + std::to_string(size) + " numbers, found " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(v)) fail(key, "element " + std::to_string(i) + " is not finite");
    check_bounds(key, v, bounds);
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ConfigMap::strings(const std::string& key) const {
  const YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key, "element " + std::to_string(i) + " is not a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

ConfigMap ConfigMap::map(const std::string& key) const {
  const YAML::Node n = child(key);
  if (!n.IsMap()) fail(key, "expected a map");
  auto state = std::make_shared<State>();
  state->file = state_->file;
  state->path = full_key(key);
  state->node = n;
  state_->children.push_back(state);
  return ConfigMap(state);
}

std::optional<ConfigMap> ConfigMap::map_if(const std::string& key) const {
  state_->used.insert(key);
  if (!has(key)) return std::nullopt;
  return map(key);
}

std::vector<ConfigMap> ConfigMap::maps(const std::string& key) const {
  const YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of maps");
  std::vector<ConfigMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "element " + std::to_string(i) + " is not a map");
    auto state = std::make_shared<State>();
    state->file = state_->file;
    state->path = full_key(key) + "[" + std::to_string(i) + "]";
    state->node = n[i];
    state_->children.push_back(state);
    out.push_back(ConfigMap(state));
  }
  return out;
}

std::vector<std::string> ConfigMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : state_->node) out.push_back(kv.first.Scalar());
  return out;
}

void ConfigMap::finish() const {
  for (const auto& kv : state_->node) {
    const std::string key = kv.first.Scalar();
    if (state_->used.count(key) == 0) {
      std::string known;
      for (const auto& k : state_->used) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(line_of(state_->file, kv.first) + ": key '" + full_key(key) +
                        "': unknown key" + (known.empty() ? "" : " (known here: " + known + ")"));
    }
  }
  for (const auto& c : state_->children) ConfigMap(c).finish();
}

}  // namespace tweezers::common
