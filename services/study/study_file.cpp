#include "services/study/study_file.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "common/config.hpp"

namespace tweezers::study {

namespace {

using common::ConfigError;

std::string where(const std::string& file, const YAML::Node& n) {
  return file + ":" + std::to_string(n.Mark().line + 1);
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& n, const std::string& key,
                       const std::string& what) {
  throw ConfigError(where(file, n) + ": key '" + key + "': " + what);
}

void only_keys(const std::string& file, const YAML::Node& map, const std::string& prefix,
               const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) fail(file, kv.first, prefix + k, "unknown key");
  }
}

std::string text(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(file, n, key, "must be a string");
  return n.as<std::string>();
}

bool plain_word(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == '=' || c == '+';
  });
}

double number(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(file, n, key, "must be a number");
  const std::string s = n.as<std::string>();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    fail(file, n, key, "'" + s + "' is not a number");
  return v;
}

std::vector<Override> overrides(const std::string& file, const YAML::Node& set,
                                const std::string& key) {
  if (!set.IsMap()) fail(file, set, key, "must be a map of 'target.key: value'");
  std::vector<Override> out;
  for (const auto& kv : set) {
    const std::string k = kv.first.as<std::string>();
    if (k.find('.') == std::string::npos || k.front() == '.' || k.back() == '.' ||
        k.find("..") != std::string::npos)
      fail(file, kv.first, key + "." + k, "must read 'target.key' (e.g. servo.plane.a)");
    if (kv.second.IsNull()) fail(file, kv.first, key + "." + k, "has no value");
    out.push_back({k, YAML::Clone(kv.second), where(file, kv.first)});
  }
  return out;
}

Variant variant(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) fail(file, n, key, "must be a map with a name");
  only_keys(file, n, key + ".", {"name", "claim", "set"});
  if (!n["name"]) fail(file, n, key + ".name", "is required");
  Variant v;
  v.name = text(file, n["name"], key + ".name");
  if (!plain_word(v.name)) fail(file, n["name"], key + ".name", "must be a plain word");
  if (n["claim"]) v.claim = text(file, n["claim"], key + ".claim");
  if (n["set"]) v.set = overrides(file, n["set"], key + ".set");
  v.where = where(file, n);
  return v;
}

// One variant per value: each sets every key of the sweep to that value.
void sweep(const std::string& file, const YAML::Node& n, const std::string& key, Study& s) {
  if (!n.IsMap()) fail(file, n, key, "must be a map");
  only_keys(file, n, key + ".", {"axis", "unit", "keys", "values", "x", "nominal", "claim"});
  for (const char* required : {"axis", "keys", "values"})
    if (!n[required]) fail(file, n, key + "." + required, "is required");
  Sweep sw;
  sw.axis = text(file, n["axis"], key + ".axis");
  if (!plain_word(sw.axis)) fail(file, n["axis"], key + ".axis", "must be a plain word");
  if (n["unit"]) sw.unit = text(file, n["unit"], key + ".unit");
  if (n["nominal"]) {
    sw.has_nominal = true;
    sw.nominal = number(file, n["nominal"], key + ".nominal");
  }
  const YAML::Node keys = n["keys"], values = n["values"], xs = n["x"];
  if (!keys.IsSequence() || keys.size() == 0)
    fail(file, keys, key + ".keys", "must be a non-empty list of 'target.key'");
  if (!values.IsSequence() || values.size() == 0)
    fail(file, values, key + ".values", "must be a non-empty list");
  if (xs && (!xs.IsSequence() || xs.size() != values.size()))
    fail(file, xs, key + ".x", "must be a list as long as values (the plotted axis values)");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string vkey = key + ".values[" + std::to_string(i) + "]";
    Variant v;
    v.axis = sw.axis;
    if (xs) {
      v.x = number(file, xs[i], key + ".x[" + std::to_string(i) + "]");
    } else if (values[i].IsScalar()) {
      v.x = number(file, values[i], vkey);
    } else {
      fail(file, values[i], vkey, "is not a number: give the plotted values in 'x'");
    }
    std::ostringstream label;
    label << sw.axis << "=" << v.x;
    v.name = label.str();
    if (n["claim"]) v.claim = text(file, n["claim"], key + ".claim");
    for (const auto& k : keys) {
      const std::string kk = text(file, k, key + ".keys");
      if (kk.find('.') == std::string::npos) fail(file, k, key + ".keys", "must read 'target.key'");
      v.set.push_back({kk, YAML::Clone(values[i]), where(file, values[i])});
    }
    v.where = where(file, values[i]);
    s.variants.push_back(std::move(v));
  }
  s.sweeps.push_back(sw);
}

}  // namespace

const std::vector<std::string>& known_scenarios() {
  static const std::vector<std::string> k = {"plane_slide", "upward", "downward"};
  return k;
}

Study parse_study(const std::string& text_in, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text_in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(file + ":1: a study file is a map");
  only_keys(
      file, root, "",
      {"name", "description", "scenarios", "trials", "seed", "baseline", "variants", "sweeps"});
  Study s;
  s.file = file;
  for (const char* required : {"name", "scenarios", "variants"})
    if (!root[required]) throw ConfigError(file + ":1: key '" + required + "': is required");
  s.name = text(file, root["name"], "name");
  if (root["description"]) s.description = text(file, root["description"], "description");
  const YAML::Node sc = root["scenarios"];
  if (!sc.IsSequence() || sc.size() == 0) fail(file, sc, "scenarios", "must be a non-empty list");
  for (const auto& n : sc) {
    const std::string name = text(file, n, "scenarios");
    const auto& known = known_scenarios();
    if (std::find(known.begin(), known.end(), name) == known.end())
      fail(file, n, "scenarios", "'" + name + "' is not one of plane_slide, upward, downward");
    if (std::find(s.scenarios.begin(), s.scenarios.end(), name) != s.scenarios.end())
      fail(file, n, "scenarios", "'" + name + "' is listed twice");
    s.scenarios.push_back(name);
  }
  if (root["trials"]) {
    const double t = number(file, root["trials"], "trials");
    if (t < 1 || t > 100000 || t != std::floor(t))
      fail(file, root["trials"], "trials", "must be an integer 1..100000");
    s.trials = static_cast<int>(t);
  }
  if (root["seed"]) {
    const std::string v = text(file, root["seed"], "seed");
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), s.seed);
    if (ec != std::errc() || end != v.data() + v.size())
      fail(file, root["seed"], "seed", "must be an unsigned integer");
  }
  const YAML::Node vs = root["variants"];
  if (!vs.IsSequence() || vs.size() == 0) fail(file, vs, "variants", "must be a non-empty list");
  for (std::size_t i = 0; i < vs.size(); ++i)
    s.variants.push_back(variant(file, vs[i], "variants[" + std::to_string(i) + "]"));
  if (root["sweeps"]) {
    const YAML::Node sw = root["sweeps"];
    if (!sw.IsSequence()) fail(file, sw, "sweeps", "must be a list");
    for (std::size_t i = 0; i < sw.size(); ++i)
      sweep(file, sw[i], "sweeps[" + std::to_string(i) + "]", s);
  }
  std::set<std::string> names;
  for (const auto& v : s.variants) {
    if (!names.insert(v.name).second)
      throw ConfigError(v.where + ": key 'name': variant '" + v.name + "' is defined twice");
  }
  s.baseline = root["baseline"] ? text(file, root["baseline"], "baseline") : s.variants[0].name;
  if (!names.count(s.baseline))
    fail(file, root["baseline"], "baseline", "'" + s.baseline + "' is not a variant");
  return s;
}

Study load_study_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ConfigError(path + ": cannot read the study file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_study(ss.str(), path);
}

}  // namespace tweezers::study
