#pragma once
// Whether the pipeline's endpoints have matched each other on both sides, from what each
// node reports. With DDS Security a writer matches a reader once it holds the reader's
// keys, and the reader matches the writer once it holds the writer's: either side can
// be matched while the other is not, and a sample sent then is lost (best effort) or
// waits for a repair. So a link is up only when both of its ends count the other.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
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

// The nodes whose links the cell runs on; the rest (monitor, recorder) observe.
inline const std::vector<std::string> kCellNodes{"sim", "tracker", "servo"};

// The cell's endpoints and the runner's own ("trials"), without the observers'.
std::vector<Endpoint> cell_endpoints(const std::vector<Endpoint>& all);

// When the pipeline counts as up, from successive looks at its endpoints: every link up
// for a settling time (one diagnostics period and a little more, so an observer already
// on the domain reports in it and is then waited for too, getting a trial's first frame).
// An observer's link is waited for only so long: a stalled DDS Security handshake with it
// must not hold the cell's own links.
class ReadyGate {
 public:
  struct Timing {
    std::uint64_t settle_ns = 1'100'000'000ULL;
    std::uint64_t observer_grace_ns = 10'000'000'000ULL;
  };
  ReadyGate(std::uint64_t start_ns, Timing timing) : start_ns_(start_ns), timing_(timing) {}
  explicit ReadyGate(std::uint64_t start_ns) : ReadyGate(start_ns, Timing{}) {}

  // One look at the endpoints at now_ns; true once ready.
  bool update(const std::vector<Endpoint>& all, std::uint64_t now_ns);
  // What was not up at the last look ("" when all was).
  const std::string& missing() const { return missing_; }
  // What the runner started without, once (then ""), to be warned about.
  std::string take_observer_warning() { return std::exchange(observer_warning_, {}); }

 private:
  std::uint64_t start_ns_;
  Timing timing_;
  std::uint64_t up_since_ = 0;
  bool observers_waived_ = false;
  std::string missing_;
  std::string observer_warning_;
};

}  // namespace tweezers::trials
