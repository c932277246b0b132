#include "common/launch_compose.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "common/component_argv.hpp"

namespace tweezers::launch {

namespace {

// What only a process has: a node of a group starts, restarts and stops with the group.
constexpr const char* kProcessOnlyKeys[] = {"restart",       "max_restarts",  "restart_backoff_s",
                                            "start_delay_s", "ready_pattern", "ready_timeout_s"};

ProcessSpec parse_group_process(const common::ConfigMap& m) {
  ProcessSpec p;
  p.where = m.where();
  p.name = m.string("name");
  p.executable = m.string_or("executable", "tweezers-container");
  if (p.executable.empty()) m.fail("executable", "must not be empty");
  p.dds = false;  // each node's own arguments carry --domain and --qos
  read_supervision(m, p);
  return p;
}

std::string names_of(const std::vector<ProcessSpec>& processes) {
  std::string out;
  for (const auto& p : processes) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

// The node's index in processes; fails at the group's nodes key when there is none.
std::size_t find_node(const common::ConfigMap& group, const std::string& name,
                      const std::vector<ProcessSpec>& processes) {
  for (std::size_t i = 0; i < processes.size(); ++i) {
    if (processes[i].name == name) return i;
  }
  group.fail("nodes", "no process named '" + name + "' (processes: " + names_of(processes) + ")");
}

void check_member(const common::ConfigMap& entry, const ProcessSpec& p, const ProcessSpec& group) {
  const std::string in =
      "'" + p.name + "' runs in composed group '" + group.name + "' (" + group.where + ")";
  if (!p.dds) entry.fail("dds", in + ": only DDS nodes compose (a tool stays a process)");
  for (const char* key : kProcessOnlyKeys) {
    if (entry.has(key)) {
      entry.fail(key, in + ", which starts, restarts and stops as one process: give '" +
                          std::string(key) + "' to the group");
    }
  }
}

}  // namespace

std::vector<ComposedSpec> parse_composed(const common::ConfigMap& root,
                                         const std::vector<common::ConfigMap>& entries,
                                         const std::vector<ProcessSpec>& processes) {
  std::vector<ComposedSpec> groups;
  if (!root.has("composed")) return groups;
  const auto list = root.maps("composed");
  if (list.empty()) root.fail("composed", "lists no group (leave the key out for none)");
  std::map<std::string, std::string> group_of;  // node -> its group
  for (const auto& m : list) {
    ComposedSpec g{parse_group_process(m), m.strings("nodes")};
    const auto& name = g.process.name;
    if (std::any_of(processes.begin(), processes.end(),
                    [&](const ProcessSpec& p) { return p.name == name; })) {
      m.fail("name", "'" + name + "' is also a process's name");
    }
    for (const auto& other : groups) {
      if (other.process.name == name) m.fail("name", "group name '" + name + "' is used twice");
    }
    if (g.nodes.empty()) m.fail("nodes", "lists no node");
    for (const auto& node : g.nodes) {
      const std::size_t i = find_node(m, node, processes);
      if (const auto it = group_of.find(node); it != group_of.end()) {
        m.fail("nodes", "'" + node + "' is already in group '" + it->second + "'");
      }
      group_of[node] = name;
      check_member(entries[i], processes[i], g.process);
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

LaunchSpec compose(const LaunchSpec& spec) {
  LaunchSpec out = spec;
  out.composed.clear();
  out.processes.clear();
  std::map<std::string, const ComposedSpec*> group_of;
  for (const auto& g : spec.composed) {
    if (!g.process.enabled) continue;  // composition off: its nodes run as processes
    for (const auto& n : g.nodes) group_of[n] = &g;
  }
  std::set<const ComposedSpec*> placed;
  for (const auto& p : spec.processes) {
    const auto it = group_of.find(p.name);
    if (it == group_of.end()) {
      out.processes.push_back(p);
      continue;
    }
    const ComposedSpec& g = *it->second;
    if (!placed.insert(&g).second) continue;
    ProcessSpec c = g.process;
    std::vector<common::ComponentRun> runs;
    std::map<std::string, std::string> env;
    for (const auto& name : g.nodes) {
      const auto& n = *std::find_if(spec.processes.begin(), spec.processes.end(),
                                    [&](const ProcessSpec& q) { return q.name == name; });
      if (!n.enabled) continue;
      if (!n.dds) {
        throw std::invalid_argument("process '" + n.name + "' (" + n.where + ") runs in group '" +
                                    g.process.name + "' but is not a DDS node (dds: false)");
      }
      auto argv = command_line(spec, n, n.executable);
      runs.push_back({std::filesystem::path(n.executable).filename().string(), n.rt_priority,
                      n.cpus, std::vector<std::string>(argv.begin() + 1, argv.end())});
      c.required = c.required || n.required;
      for (const auto& [k, v] : n.env) {
        if (const auto e = env.find(k); e != env.end() && e->second != v) {
          throw std::invalid_argument("group '" + g.process.name + "' (" + g.process.where +
                                      "): its nodes set $" + k + " to '" + e->second +
                                      "' and to '" + v + "', one process has one environment");
        }
        if (env.emplace(k, v).second) c.env.emplace_back(k, v);
      }
    }
    c.enabled = !runs.empty();
    c.args = common::component_argv(runs);
    out.processes.push_back(std::move(c));
  }
  return out;
}

}  // namespace tweezers::launch
