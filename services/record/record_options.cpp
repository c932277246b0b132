#include "services/record/record_options.hpp"

#include <sstream>

#include "common/cli.hpp"
#include "services/record/catalog.hpp"

namespace tweezers::record {

std::uint64_t parse_frames(const std::string& text) {
  if (text == "all") return 1;
  if (text == "none") return 0;
  if (text.rfind("every:", 0) == 0) {
    const long long n = common::parse_int(text.substr(6), "--frames every:N");
    if (n < 1) throw common::CliError("--frames every:N needs N >= 1, got '" + text + "'");
    return static_cast<std::uint64_t>(n);
  }
  throw common::CliError("--frames must be all, none or every:N, got '" + text + "'");
}

std::vector<std::string> parse_topics(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string t;
  while (std::getline(in, t, ',')) {
    if (t.empty()) continue;
    if (find_topic(t) == nullptr) {
      std::string known;
      for (const TopicInfo& i : all_topics())
        known += std::string(known.empty() ? "" : ", ") + i.topic;
      throw common::CliError("--topics: unknown topic '" + t + "' (known: " + known + ")");
    }
    out.push_back(t);
  }
  if (out.empty()) throw common::CliError("--topics: no topic given");
  return out;
}

}  // namespace tweezers::record
