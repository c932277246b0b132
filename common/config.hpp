#pragma once
// YAML configuration, read once at start-up into the caller's immutable structs.
//
//   auto root = ConfigMap::load_file("config/services/servo.yaml");
//   ServoConfig c{root.number("gain", {.min = 0.0, .min_exclusive = true}),
//                 root.integer_or("rate_hz", 1000, {.min = 1, .max = 10000})};
//   root.finish();   // refuses keys that nothing read: a typo is an error, not a default
//
// Every error is a ConfigError whose message reads "FILE:LINE: key 'a.b': what is wrong".
#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tweezers::common {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
};

class ConfigMap {
 public:
  static ConfigMap load_file(const std::string& path);
  // Parses text as if it were the file `name` (for tests and embedded defaults).
  static ConfigMap load_string(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;

  double number(const std::string& key, Bounds bounds = {}) const;
  double number_or(const std::string& key, double fallback, Bounds bounds = {}) const;
  long long integer(const std::string& key, Bounds bounds = {}) const;
  long long integer_or(const std::string& key, long long fallback, Bounds bounds = {}) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  // A string that must be one of choices.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  // A list of numbers; size 0 means any length.
  std::vector<double> numbers(const std::string& key, std::size_t size = 0,
                              Bounds bounds = {}) const;
  std::vector<std::string> strings(const std::string& key) const;
  ConfigMap map(const std::string& key) const;
  std::optional<ConfigMap> map_if(const std::string& key) const;
  std::vector<ConfigMap> maps(const std::string& key) const;  // a list of maps
  // Keys of this map, in file order (for maps whose keys are names, e.g. joints).
  std::vector<std::string> keys() const;

  // Throws on any key of this map or of a map read from it that nothing asked for.
  void finish() const;

  // "FILE:LINE" of a key (or of the map itself for an empty key).
  std::string where(const std::string& key = "") const;
  // Throws ConfigError located at key: for checks across several values.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const;
  // The folder of the file, to resolve relative paths in it.
  std::string directory() const;

 private:
  struct State;
  explicit ConfigMap(std::shared_ptr<State> state);
  YAML::Node child(const std::string& key) const;  // marks key used; throws if missing
  std::string full_key(const std::string& key) const;
  void check_bounds(const std::string& key, double value, const Bounds& bounds) const;
  std::shared_ptr<State> state_;
};

}  // namespace tweezers::common
