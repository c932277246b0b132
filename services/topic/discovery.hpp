#pragma once
// tweezers-topic list: what a domain's participants announce (ros2 topic list -v): every
// topic with its type and who writes and reads it, heard through Fast DDS's discovery
// callbacks over a listening window.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tweezers::topic {

struct TopicEntry {
  std::string topic;
  std::set<std::string> types;
  std::multiset<std::string> writers;  // participant names, one per writer
  std::multiset<std::string> readers;
};

// Listens on domain for seconds and returns the topics seen, sorted by name. qos_file:
// the XML profiles (resolve_qos_file's rules). Throws std::runtime_error on failure.
std::vector<TopicEntry> discover_topics(int domain, const std::string& qos_file, double seconds);

}  // namespace tweezers::topic
