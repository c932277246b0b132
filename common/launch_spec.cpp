#include "common/launch_spec.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/cli.hpp"
#include "common/launch_compose.hpp"

namespace tweezers::launch {

namespace {

namespace fs = std::filesystem;

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 31) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// Paths in a launch file are relative to the file, so it works from any directory; made
// absolute, so a child that changes directory still finds its config.
std::string relative_to(const std::string& dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute() || dir.empty()) return path;
  std::error_code ec;
  const fs::path joined = fs::absolute(fs::path(dir) / path, ec);
  return (ec ? fs::path(dir) / path : joined).lexically_normal().string();
}

RestartPolicy parse_policy(const std::string& text) {
  if (text == "never") return RestartPolicy::kNever;
  if (text == "on-failure") return RestartPolicy::kOnFailure;
  throw std::invalid_argument("'" + text + "' is not one of: never, on-failure");
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

// A CPU id for sched_setaffinity: 0..1023 (CPU_SETSIZE).
int parse_cpu(const std::string& text) {
  long long n = 0;
  try {
    n = common::parse_int(text, "cpu");
  } catch (const common::CliError&) {
    throw std::invalid_argument("'" + text + "' is not a CPU number");
  }
  if (n < 0 || n > 1023) throw std::invalid_argument("CPU " + text + " is not in [0, 1023]");
  return static_cast<int>(n);
}

bool parse_bool(const std::string& text, const std::string& what) {
  if (text == "true" || text == "yes" || text == "1") return true;
  if (text == "false" || text == "no" || text == "0") return false;
  throw std::invalid_argument(what + ": '" + text + "' is not true or false");
}

ProcessSpec parse_process(const common::ConfigMap& m, const std::string& dir) {
  ProcessSpec p;
  p.where = m.where();
  p.name = m.string("name");
  if (!valid_name(p.name)) {
    m.fail("name", "'" + p.name + "' must be 1-31 characters of letters, digits, '_' or '-'");
  }
  p.executable = m.string("executable");
  if (p.executable.empty()) m.fail("executable", "must not be empty");
  if (m.has("args")) p.args = m.strings("args");
  p.config = relative_to(dir, m.string_or("config", ""));
  p.config_where = m.where("config");
  p.dds = m.boolean_or("dds", true);
  read_supervision(m, p);
  p.rt_priority = static_cast<int>(m.integer_or("rt_priority", 0, {.min = 0, .max = 99}));
  if (m.has("cpus")) {
    for (const double c : m.numbers("cpus", 0, {.min = 0.0, .max = 1023.0})) {
      if (c != static_cast<double>(static_cast<int>(c))) {
        m.fail("cpus", "CPU numbers are whole numbers, not " + std::to_string(c));
      }
      p.cpus.push_back(static_cast<int>(c));
    }
    if (p.cpus.empty()) m.fail("cpus", "lists no CPU (leave the key out for any CPU)");
  }
  if (auto env = m.map_if("env")) {
    for (const auto& key : env->keys()) p.env.emplace_back(key, env->string(key));
  }
  return p;
}

}  // namespace

void read_supervision(const common::ConfigMap& m, ProcessSpec& p) {
  p.restart = m.choice_or("restart", "never", {"never", "on-failure"}) == "never"
                  ? RestartPolicy::kNever
                  : RestartPolicy::kOnFailure;
  p.max_restarts = static_cast<int>(m.integer_or("max_restarts", 3, {.min = 0, .max = 1000}));
  p.restart_backoff_s = m.number_or("restart_backoff_s", 0.5, {.min = 0.0, .max = 600.0});
  p.start_delay_s = m.number_or("start_delay_s", 0.0, {.min = 0.0, .max = 600.0});
  p.ready_pattern = m.string_or("ready_pattern", "");
  p.ready_timeout_s =
      m.number_or("ready_timeout_s", 10.0, {.min = 0.0, .max = 600.0, .min_exclusive = true});
  p.required = m.boolean_or("required", false);
  p.enabled = m.boolean_or("enabled", true);
}

LaunchSpec load_launch_file(const std::string& path) {
  return parse_launch(common::ConfigMap::load_file(path));
}

LaunchSpec parse_launch(const common::ConfigMap& root) {
  LaunchSpec spec;
  spec.file = root.file();
  const std::string dir = root.directory();
  spec.domain = static_cast<int>(root.integer_or("domain", 0, {.min = 0, .max = 232}));
  spec.qos = relative_to(dir, root.string_or("qos", ""));
  if (!spec.qos.empty() && !fs::is_regular_file(spec.qos)) {
    root.fail("qos", "no such file '" + spec.qos + "'");
  }
  spec.camera_rate_hz = root.number_or("camera_rate_hz", -1.0, {.min = 0.0, .max = 100000.0});
  spec.grace_period_s = root.number_or("grace_period_s", 3.0, {.min = 0.0, .max = 600.0});
  spec.startup_s = root.number_or("startup_s", 1.0, {.min = 0.0, .max = 600.0});
  spec.max_backoff_s =
      root.number_or("max_backoff_s", 10.0, {.min = 0.0, .max = 3600.0, .min_exclusive = true});
  const auto list = root.maps("processes");
  if (list.empty()) root.fail("processes", "lists no process");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ProcessSpec p = parse_process(list[i], dir);
    if (!names.insert(p.name).second) {
      list[i].fail("name", "process name '" + p.name + "' is used twice");
    }
    spec.processes.push_back(std::move(p));
  }
  spec.composed = parse_composed(root, list, spec.processes);
  root.finish();
  return spec;
}

void set_domain(LaunchSpec& spec, long long domain) {
  if (domain < 0 || domain > 232) {
    throw std::invalid_argument("domain " + std::to_string(domain) + " is out of range [0, 232]");
  }
  spec.domain = static_cast<int>(domain);
}

void set_camera_rate(LaunchSpec& spec, double hz) {
  if (!(hz >= 0.0 && hz <= 100000.0)) {
    throw std::invalid_argument("camera rate " + std::to_string(hz) +
                                " Hz is out of range [0, 100000] (0: no deadlines)");
  }
  spec.camera_rate_hz = hz;
}

void apply_override(LaunchSpec& spec, const std::string& assignment) {
  const auto what = "--set '" + assignment + "'";
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw std::invalid_argument(what + ": expected NAME.KEY=VALUE");
  }
  const std::string name = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string value = assignment.substr(eq + 1);
  ProcessSpec* p = nullptr;
  std::string known;
  for (auto& candidate : spec.processes) {
    if (candidate.name == name) p = &candidate;
    known += (known.empty() ? "" : ", ") + candidate.name;
  }
  if (p == nullptr) {
    throw std::invalid_argument(what + ": no process named '" + name + "' in " + spec.file +
                                " (processes: " + known + ")");
  }
  try {
    if (key == "executable") {
      if (value.empty()) throw std::invalid_argument("must not be empty");
      p->executable = value;
    } else if (key == "config") {
      p->config = value;
      p->config_where = "--set " + name + ".config";
    } else if (key == "args") {
      p->args = split_words(value);
    } else if (key == "arg") {
      p->args.push_back(value);
    } else if (key == "restart") {
      p->restart = parse_policy(value);
    } else if (key == "max_restarts") {
      const long long n = common::parse_int(value, "value");
      if (n < 0 || n > 1000) throw std::invalid_argument("must be in [0, 1000]");
      p->max_restarts = static_cast<int>(n);
    } else if (key == "restart_backoff_s" || key == "start_delay_s" || key == "ready_timeout_s") {
      const double v = common::parse_double(value, "value");
      if (v < 0.0 || v > 600.0) throw std::invalid_argument("must be in [0, 600]");
      if (key == "restart_backoff_s") p->restart_backoff_s = v;
      if (key == "start_delay_s") p->start_delay_s = v;
      if (key == "ready_timeout_s") {
        if (v == 0.0) throw std::invalid_argument("must be more than 0");
        p->ready_timeout_s = v;
      }
    } else if (key == "ready_pattern") {
      p->ready_pattern = value;
    } else if (key == "required") {
      p->required = parse_bool(value, "value");
    } else if (key == "enabled") {
      p->enabled = parse_bool(value, "value");
    } else if (key == "dds") {
      p->dds = parse_bool(value, "value");
    } else if (key == "rt_priority") {
      const long long n = common::parse_int(value, "value");
      if (n < 0 || n > 99) throw std::invalid_argument("must be in [0, 99] (0: normal scheduling)");
      p->rt_priority = static_cast<int>(n);
    } else if (key == "cpus") {
      p->cpus.clear();
      std::string item;
      std::istringstream in(value);
      while (std::getline(in, item, ',')) {
        if (!item.empty()) p->cpus.push_back(parse_cpu(item));
      }
    } else if (key.rfind("env.", 0) == 0 && key.size() > 4) {
      p->env.emplace_back(key.substr(4), value);
    } else {
      throw std::invalid_argument(
          "unknown key '" + key +
          "' (known: executable, config, args, arg, restart, max_restarts, restart_backoff_s, "
          "start_delay_s, ready_pattern, ready_timeout_s, required, enabled, dds, rt_priority, "
          "cpus, env.VAR)");
    }
  } catch (const common::CliError& e) {
    throw std::invalid_argument(what + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

std::vector<std::string> missing_files(const LaunchSpec& spec) {
  std::vector<std::string> problems;
  for (const auto& p : spec.processes) {
    std::error_code ec;
    if (p.enabled && !p.config.empty() && !fs::is_regular_file(p.config, ec)) {
      problems.push_back(p.config_where + ": process '" + p.name + "': config file '" + p.config +
                         "' does not exist");
    }
  }
  return problems;
}

double restart_delay_s(const ProcessSpec& p, int restarts_done, double max_backoff_s) {
  const double delay = p.restart_backoff_s * std::pow(2.0, std::min(restarts_done, 30));
  return std::min(delay, max_backoff_s);
}

std::string resolve_executable(const std::string& executable, const std::string& bin_dir,
                               const std::string& path_env) {
  const auto runnable = [](const std::string& candidate) {
    std::error_code ec;
    return fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0;
  };
  if (executable.find('/') != std::string::npos) {
    return runnable(executable) ? executable : std::string();
  }
  if (!bin_dir.empty()) {
    const std::string candidate = (fs::path(bin_dir) / executable).string();
    if (runnable(candidate)) return candidate;
  }
  std::istringstream dirs(path_env);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = (fs::path(dir) / executable).string();
    if (runnable(candidate)) return candidate;
  }
  return {};
}

std::vector<std::string> command_line(const LaunchSpec& spec, const ProcessSpec& p,
                                      const std::string& resolved_executable) {
  std::vector<std::string> argv{resolved_executable};
  if (!p.config.empty()) {
    argv.push_back("--config");
    argv.push_back(p.config);
  }
  if (p.dds) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(spec.domain));
    if (!spec.qos.empty()) {
      argv.push_back("--qos");
      argv.push_back(spec.qos);
    }
  }
  argv.insert(argv.end(), p.args.begin(), p.args.end());
  return argv;
}

std::vector<std::pair<std::string, std::string>> child_environment(const LaunchSpec& spec,
                                                                   const ProcessSpec& p) {
  std::vector<std::pair<std::string, std::string>> env{
      {"TWEEZERS_DOMAIN", std::to_string(spec.domain)}, {"TWEEZERS_NODE_NAME", p.name}};
  if (!spec.qos.empty()) env.emplace_back("FASTRTPS_DEFAULT_PROFILES_FILE", spec.qos);
  if (spec.camera_rate_hz >= 0.0) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", spec.camera_rate_hz);
    env.emplace_back("TWEEZERS_CAMERA_RATE_HZ", rate);
  }
  env.insert(env.end(), p.env.begin(), p.env.end());
  return env;
}

}  // namespace tweezers::launch
