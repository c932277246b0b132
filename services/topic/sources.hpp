#pragma once
// Where tweezers-topic's samples come from: a live domain (an observer's reader, stamped
// when taken) or a recorded MCAP file (decoded from its CDR, stamped with its log time).
// Both call fn(const Sample&, time_ns) until it returns false or the source ends.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "common/clock.hpp"
#include "runtime/node.hpp"
#include "runtime/observer.hpp"
#include "runtime/shutdown.hpp"
#include "services/record/catalog.hpp"
#include "services/record/cdr.hpp"
#include "services/record/mcap_reader.hpp"

namespace tweezers::topic {

struct SourceEnd {
  std::uint64_t samples = 0;
  std::uint64_t undecodable = 0;
  std::string problem;   // a truncated or corrupt file, said once at the end
  bool corrupt = false;  // problem is corruption, not an interrupted recording's end
};

template <class PST, class Fn>
SourceEnd live_samples(runtime::Node& node, const record::TopicInfo& t,
                       runtime::ShutdownSignal& shutdown, double duration_s, Fn&& fn) {
  using Sample = typename PST::type;
  runtime::EntityOverrides o = runtime::observer_overrides(t.topic, t.role, false, false);
  o.deadline = std::chrono::nanoseconds(0);
  if (t.kind != record::TopicKind::kFrame) o.depth = 256;
  auto reader = node.make_reader<PST>(t.topic, t.role, o);
  SourceEnd end;
  const std::uint64_t until =
      duration_s > 0 ? common::monotonic_ns() + static_cast<std::uint64_t>(duration_s * 1e9) : 0;
  bool go = true;
  while (go && !shutdown.requested() && (until == 0 || common::monotonic_ns() < until)) {
    if (!reader.wait(std::chrono::milliseconds(100))) continue;
    reader.take_loaned(
        [&](const Sample& s, const auto&) {
          if (!go) return;
          ++end.samples;
          go = fn(s, common::monotonic_ns());
        },
        16);
  }
  end.undecodable = reader.health().malformed.load();
  return end;
}

template <class PST, class Fn>
SourceEnd file_samples(const std::string& path, const record::TopicInfo& t, Fn&& fn) {
  using Sample = typename PST::type;
  record::McapReader reader(path);
  PST type;
  auto sample = std::make_unique<Sample>();  // a Frame is 1.3 MB: not on the stack
  SourceEnd end;
  record::McapReader::Handlers h;
  h.on_message = [&](const record::ChannelInfo& c, const record::MessageView& m) {
    if (c.topic != t.topic) return true;
    if (!record::from_cdr(type, m.data, m.size, *sample)) {
      ++end.undecodable;
      return true;
    }
    ++end.samples;
    return fn(static_cast<const Sample&>(*sample), m.log_time);
  };
  const record::ReadResult r = reader.read(h);
  end.corrupt = !r.error.empty();
  if (end.corrupt) end.problem = r.error;  // names the file and the offset
  if (r.truncated) end.problem = r.truncation;
  return end;
}

}  // namespace tweezers::topic
