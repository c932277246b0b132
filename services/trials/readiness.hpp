#pragma once
// Whether the pipeline's endpoints have matched each other on both sides, from what each
// node reports. With DDS Security a writer matches a reader once it holds the reader's
// keys, and the reader matches the writer once it holds the writer's: either side can
// be matched while the other is not, and a sample sent then is lost (best effort) or
// waits for a repair. So a link is up only when both of its ends count the other.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tweezers::trials {

// One node's endpoint: "w:topic" or "r:topic" and how many remote endpoints it matched.
struct Endpoint {
  std::string node;
  std::string name;  // "w:hand/joint_command", "r:camera/frame"
  int matched = 0;
};

// The endpoints each node reports in its diagnostics counters ("matched w:topic" = n),
// keyed "node counter" as the trial runner keeps them.
std::vector<Endpoint> endpoints_from_counters(const std::map<std::string, std::uint64_t>& counters);

// What keeps the pipeline from being ready, "" when nothing: a required node that has not
// reported, or an endpoint that matched fewer remote endpoints than the reporting nodes
// have on the other side of its topic (every reader of a writer's topic, every writer of
// a reader's). Endpoints of nodes that report nothing are not expected, so a recorder or
// a second monitor neither holds the start nor is waited for.
std::string unready_links(const std::vector<Endpoint>& endpoints,
                          const std::vector<std::string>& required_nodes);

}  // namespace tweezers::trials
