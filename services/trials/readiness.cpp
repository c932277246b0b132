#include "services/trials/readiness.hpp"

#include <algorithm>
#include <set>

namespace tweezers::trials {

namespace {

const std::string kPrefix = "matched ";

bool is_writer(const std::string& name) {
  return name.rfind("w:", 0) == 0;
}

std::string topic_of(const std::string& name) {
  return name.size() > 2 ? name.substr(2) : std::string();
}

}  // namespace

std::vector<Endpoint> endpoints_from_counters(
    const std::map<std::string, std::uint64_t>& counters) {
  std::vector<Endpoint> out;
  for (const auto& [key, value] : counters) {
    const auto space = key.find(' ');
    if (space == std::string::npos || key.compare(space + 1, kPrefix.size(), kPrefix) != 0) {
      continue;
    }
    const std::string name = key.substr(space + 1 + kPrefix.size());
    if (name.rfind("w:", 0) != 0 && name.rfind("r:", 0) != 0) continue;
    out.push_back(
        {key.substr(0, space), name, static_cast<int>(std::min<std::uint64_t>(value, 1000))});
  }
  return out;
}

std::string unready_links(const std::vector<Endpoint>& endpoints,
                          const std::vector<std::string>& required_nodes) {
  std::set<std::string> reporting;
  for (const auto& e : endpoints) reporting.insert(e.node);
  std::string out;
  const auto add = [&out](const std::string& what) { out += (out.empty() ? "" : "; ") + what; };
  for (const auto& node : required_nodes) {
    if (!reporting.count(node)) add(node + " has not reported its endpoints");
  }
  for (const auto& e : endpoints) {
    // The other side: the other nodes' endpoints of the opposite kind on the same topic.
    std::vector<std::string> peers;
    for (const auto& p : endpoints) {
      if (p.node != e.node && is_writer(p.name) != is_writer(e.name) &&
          topic_of(p.name) == topic_of(e.name)) {
        peers.push_back(p.node);
      }
    }
    if (e.matched >= static_cast<int>(peers.size())) continue;
    std::string names;
    for (const auto& p : peers) names += (names.empty() ? "" : ", ") + p;
    add(e.node + " " + e.name + " matched " + std::to_string(e.matched) + " of " +
        std::to_string(peers.size()) + " (" + names + ")");
  }
  return out;
}

std::vector<Endpoint> cell_endpoints(const std::vector<Endpoint>& all) {
  std::vector<Endpoint> out;
  for (const Endpoint& e : all) {
    if (e.node == "trials" ||
        std::find(kCellNodes.begin(), kCellNodes.end(), e.node) != kCellNodes.end()) {
      out.push_back(e);
    }
  }
  return out;
}

bool ReadyGate::update(const std::vector<Endpoint>& all, std::uint64_t now_ns) {
  missing_ = unready_links(all, kCellNodes);
  if (!missing_.empty() && now_ns >= start_ns_ + timing_.observer_grace_ns &&
      unready_links(cell_endpoints(all), kCellNodes).empty()) {
    if (!observers_waived_) observer_warning_ = missing_;
    observers_waived_ = true;
    missing_.clear();
  }
  if (!missing_.empty()) {
    up_since_ = 0;
  } else if (up_since_ == 0) {
    up_since_ = now_ns;
  } else if (now_ns >= up_since_ + timing_.settle_ns) {
    return true;
  }
  return false;
}

}  // namespace tweezers::trials
