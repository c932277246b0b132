#include "services/trials/restarts.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>

namespace tweezers::trials {

namespace {

ProcessRestarts& process(RestartReport& r, const std::string& name) {
  for (auto& p : r.processes) {
    if (p.name == name) return p;
  }
  r.processes.push_back({name, 0, 0, {}});
  return r.processes.back();
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

}  // namespace

int RestartReport::total_restarts() const {
  int n = 0;
  for (const auto& p : processes) n += p.restarts;
  return n;
}

RestartReport parse_launch_log(std::istream& in) {
  // Only the launcher's own lines: "[info] launch: ...", since common/log.cpp stamps every
  // Logger line led by its ISO 8601 UTC time ("2026-12-20T13:14:20.022582Z [info] launch:
  // ..."), the stamp optional so that logs from before it still read. A node's lines are
  // "[STAMP ]NAME | ..." (the launcher moves the child's own stamp to the front), never
  // "[level]" after the stamp, so they are not taken for the launcher's.
  static const std::string stamp = R"(^(?:\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(?:\.\d+)?Z )?)";
  static const std::regex started(stamp +
                                  R"(\[info\] launch: started (\S+) \(pid \d+\) at t=([0-9.]+) s)");
  static const std::regex ended(
      stamp +
      R"(\[(?:warn|error)\] launch: (\S+) (.+) after [0-9.]+ s at t=([0-9.]+) s(; restart \d+ of \d+ in ([0-9.]+) s| \(no restarts left\)|$))");
  RestartReport r;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, started)) {
      ProcessRestarts& p = process(r, m[1]);
      if (++p.starts > 1) {
        ++p.restarts;
        if (!p.outages.empty() && p.outages.back().up_s < 0.0) {
          p.outages.back().up_s = std::stod(m[2]);
        }
      }
    } else if (std::regex_search(line, m, ended)) {
      const double restart_in = m[5].matched ? std::stod(m[5]) : -1.0;
      process(r, m[1]).outages.push_back({std::stod(m[3]), -1.0, m[2], restart_in});
    }
  }
  return r;
}

RestartReport read_launch_log(const std::string& path) {
  std::ifstream in(path);
  return parse_launch_log(in);
}

double pending_restart_s(const RestartReport& r) {
  double longest = -1.0;
  for (const auto& p : r.processes) {
    if (p.outages.empty()) continue;
    const Outage& o = p.outages.back();
    if (o.up_s < 0.0 && o.restart_in_s >= 0.0) longest = std::max(longest, o.restart_in_s);
  }
  return longest;
}

bool overlaps_outage(const RestartReport& r, double start_s, double end_s) {
  for (const auto& p : r.processes) {
    for (const auto& o : p.outages) {
      const bool back_before = o.up_s >= 0.0 && o.up_s < start_s;
      if (o.down_s <= end_s && !back_before) return true;
    }
  }
  return false;
}

void mark_restart_overlaps(RestartReport& r,
                           std::vector<std::pair<std::string, std::vector<TrialRecord>>>& trials) {
  r.trials_overlapped = 0;
  for (auto& [scenario, records] : trials) {
    for (auto& t : records) {
      const double start = static_cast<double>(t.started_ns) / 1e9;
      t.restart_overlap = t.started_ns != 0 && overlaps_outage(r, start, start + t.wall_s);
      r.trials_overlapped += t.restart_overlap ? 1 : 0;
    }
  }
}

void restarts_json(common::JsonWriter& j, const RestartReport& r, double t0_s) {
  j.begin_object().key("total").value(r.total_restarts());
  j.key("trials_overlapped").value(r.trials_overlapped);
  j.key("processes").begin_array();
  for (const auto& p : r.processes) {
    j.begin_object().key("name").value(p.name).key("starts").value(p.starts);
    j.key("restarts").value(p.restarts).key("outages").begin_array();
    for (const auto& o : p.outages) {
      j.begin_object().key("down_s").value(o.down_s - t0_s);
      j.key("up_s").value(o.up_s >= 0.0 ? o.up_s - t0_s : -1.0);
      j.key("status").value(o.status).end_object();
    }
    j.end_array().end_object();
  }
  j.end_array().end_object();
}

std::string format_restarts(const RestartReport& r, double t0_s) {
  std::string out;
  for (const auto& p : r.processes) {
    if (p.outages.empty()) continue;
    out += "restarts: " + p.name + " " + std::to_string(p.restarts) + " (";
    for (std::size_t i = 0; i < p.outages.size(); ++i) {
      const Outage& o = p.outages[i];
      if (i > 0) out += "; ";
      out += o.status + " at " + seconds(o.down_s - t0_s);
      out += o.up_s >= 0.0 ? ", back at " + seconds(o.up_s - t0_s) : std::string(", not back");
    }
    out += ")\n";
  }
  if (out.empty()) return r.processes.empty() ? "" : "restarts: none\n";
  return out + "trials overlapping a restart: " + std::to_string(r.trials_overlapped) +
         " (\"restart_overlap\" in report.json)\n";
}

}  // namespace tweezers::trials
