// tweezers-record: records a domain's topics into an MCAP file (mcap.dev): schemas are the
// project's IDL (encoding omgidl), messages the CDR Fast DDS puts on the wire (cdr), log
// and publish times the samples' own stamps. It reads as an observer and never makes the
// pipeline wait: samples go to a bounded queue and a writer thread; what does not fit is
// dropped, counted per topic (system/diagnostics counters record.dropped.<topic>) and
// reported at the end.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "runtime/loop.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"
#include "services/record/catalog.hpp"
#include "services/record/cdr.hpp"
#include "services/record/mcap_writer.hpp"
#include "services/record/record_options.hpp"
#include "services/record/record_queue.hpp"
#include "services/record/record_sink.hpp"
#include "services/record/tap.hpp"
#include "services/record/thread_priority.hpp"

namespace {

using namespace tweezers;
namespace rt = tweezers::runtime;
using record::TopicInfo;

record::RecordOptions read_options(const common::Cli& cli) {
  record::RecordOptions o;
  o.out = cli.get("out");
  if (cli.has("topics")) o.topics = record::parse_topics(cli.get("topics"));
  for (const TopicInfo& i : record::all_topics()) {
    if (!cli.has("topics")) o.topics.emplace_back(i.topic);
  }
  o.duration_s = cli.get_double("duration");
  if (o.duration_s < 0) throw common::CliError("--duration must be >= 0");
  o.frame_every = record::parse_frames(cli.get("frames"));
  const std::string compression = cli.get("compression");
  const bool all_frames = o.frame_every == 1 && std::find(o.topics.begin(), o.topics.end(),
                                                          "camera/frame") != o.topics.end();
  try {
    // auto: full-rate frames (655 MB/s at 500 fps) go uncompressed, which one writer thread
    // keeps up with; lz4 otherwise.
    o.compression = compression == "auto"
                        ? (all_frames ? record::Compression::kNone : record::Compression::kLz4)
                        : record::parse_compression(compression);
  } catch (const record::McapError& e) {
    throw common::CliError(std::string("--compression: ") + e.what());
  }
  const long long chunk_kib = cli.get_int("chunk-kib");
  if (chunk_kib < 1 || chunk_kib > 1 << 20)
    throw common::CliError("--chunk-kib must be 1..1048576");
  o.chunk_bytes = static_cast<std::size_t>(chunk_kib) << 10;
  const long long qf = cli.get_int("queue-frames");
  if (qf < 1 || qf > 4096) throw common::CliError("--queue-frames must be 1..4096");
  o.queue_frames = static_cast<std::size_t>(qf);
  const long long prio = cli.get_int("rt-priority");
  if (prio < 0 || prio > 99) throw common::CliError("--rt-priority must be 0..99");
  o.rt_priority = static_cast<int>(prio);
  o.crc = cli.has("crc");
  const std::string io = cli.get("io");
  if (io != "direct" && io != "buffered") {
    throw common::CliError("--io must be direct or buffered, not '" + io + "'");
  }
  o.direct_io = io == "direct";
  o.writer_priority = cli.get("writer-priority");
  try {
    record::parse_thread_priority(o.writer_priority);
  } catch (const std::invalid_argument& e) {
    throw common::CliError(std::string("--writer-priority: ") + e.what());
  }
  return o;
}

std::size_t max_small_size() {
  std::size_t n = 0;
  for (const TopicInfo& i : record::all_topics()) {
    if (i.kind == record::TopicKind::kFrame) continue;
    n = std::max(n, record::with_type(i.kind, [](auto t) {
                   return record::max_cdr_size<typename decltype(t)::type>();
                 }));
  }
  return n;
}

struct Recording {
  std::vector<std::unique_ptr<record::TapBase>> taps;
  std::uint64_t started_ns = 0;
  std::uint64_t stopped_ns = 0;
};

void print_report(const record::RecordOptions& o, const Recording& r, const record::McapWriter& w,
                  const record::RecordQueue& q, const record::RecordSink& sink, bool json) {
  const double secs = static_cast<double>(r.stopped_ns - r.started_ns) * 1e-9;
  const record::WriterStats& ws = w.stats();
  const record::QueueStats qs = q.stats();
  std::uint64_t dropped = 0;
  for (const auto& t : r.taps) dropped += t->counters.dropped.load();
  const double mb_s = secs > 0 ? static_cast<double>(ws.uncompressed_bytes) / 1e6 / secs : 0.0;
  if (!json) {
    std::printf(
        "recorded %s: %.2f s, %llu messages, %llu chunks, %.1f MB on disk, %.1f MB/s "
        "of records, %llu dropped\n",
        o.out.c_str(), secs, static_cast<unsigned long long>(ws.messages),
        static_cast<unsigned long long>(ws.chunks), static_cast<double>(ws.bytes) / 1e6, mb_s,
        static_cast<unsigned long long>(dropped));
    for (const auto& t : r.taps) {
      std::printf("  %-20s taken %8llu  dropped %6llu  skipped %6llu  lost before %6llu\n",
                  t->info->topic, static_cast<unsigned long long>(t->counters.taken.load()),
                  static_cast<unsigned long long>(t->counters.dropped.load()),
                  static_cast<unsigned long long>(t->counters.skipped.load()),
                  static_cast<unsigned long long>(t->counters.lost.load()));
    }
    std::printf("file written %s%s%s\n", record::file_io_name(w.io()),
                w.io_fallback().empty() ? "" : ": ", w.io_fallback().c_str());
    if (!sink.error().empty()) std::printf("write error: %s\n", sink.error().c_str());
    return;
  }
  common::JsonWriter j;
  j.begin_object();
  j.key("file").value(o.out);
  j.key("seconds").value(secs);
  j.key("messages").value(static_cast<std::uint64_t>(ws.messages));
  j.key("chunks").value(static_cast<std::uint64_t>(ws.chunks));
  j.key("file_bytes").value(static_cast<std::uint64_t>(ws.bytes));
  j.key("record_bytes").value(static_cast<std::uint64_t>(ws.uncompressed_bytes));
  j.key("record_mb_per_s").value(mb_s);
  j.key("dropped").value(dropped);
  j.key("queue_peak_frames").value(static_cast<std::uint64_t>(qs.max_in_use_large));
  j.key("queue_peak_small").value(static_cast<std::uint64_t>(qs.max_in_use_small));
  j.key("write_error").value(sink.error());
  j.key("crc").value(o.crc);
  j.key("io").value(record::file_io_name(w.io()));
  j.key("io_fallback").value(w.io_fallback());
  j.key("writer_priority").value(o.writer_priority);
  j.key("priority_error").value(sink.priority_error());
  j.key("priority_raises").value(sink.priority_raises());
  j.key("topics").begin_object();
  for (const auto& t : r.taps) {
    j.key(t->info->topic).begin_object();
    j.key("taken").value(static_cast<std::uint64_t>(t->counters.taken.load()));
    j.key("dropped").value(static_cast<std::uint64_t>(t->counters.dropped.load()));
    j.key("skipped").value(static_cast<std::uint64_t>(t->counters.skipped.load()));
    j.key("failed").value(static_cast<std::uint64_t>(t->counters.failed.load()));
    j.key("lost_before").value(static_cast<std::uint64_t>(t->counters.lost.load()));
    j.end_object();
  }
  j.end_object();
  j.end_object();
  std::puts(j.str().c_str());
}

int run(const common::Cli& cli, common::Logger& log, rt::ShutdownSignal& shutdown) {
  const record::RecordOptions o = read_options(cli);
  rt::NodeOptions node_options = rt::node_options(cli);
  // An observer offers nothing and requests no deadline: it must match every writer.
  node_options.deadlines.camera_rate_hz = 0.0;
  record::WriterOptions wo;
  wo.compression = o.compression;
  wo.chunk_size = o.chunk_bytes;
  wo.crc = o.crc;
  wo.io = o.direct_io ? record::FileIo::kDirect : record::FileIo::kBuffered;
  // A chunk lends at most half the frame slots, so the takers always find free ones.
  wo.max_borrowed = std::max<std::size_t>(1, o.queue_frames / 2);
  record::McapWriter writer(o.out, wo);
  std::map<std::string, std::uint16_t> schema_ids;
  std::map<std::string, std::uint16_t> channel_ids;
  for (const std::string& topic : o.topics) {
    const TopicInfo& i = *record::find_topic(topic);
    if (i.kind == record::TopicKind::kFrame && o.frame_every == 0) continue;
    auto& sid = schema_ids[i.type_name];
    if (sid == 0) sid = writer.add_schema(i.type_name, "omgidl", record::idl_text());
    channel_ids[topic] = writer.add_channel(
        sid, topic, "cdr", {{"dds_type", i.type_name}, {"qos_role", rt::role_name(i.role)}});
  }
  const std::size_t frame_bytes = record::max_cdr_size<msgs::FramePubSubType>();
  record::RecordQueue queue(o.queue_frames, frame_bytes, o.queue_small, max_small_size());
  record::RecordSink sink(writer, queue, std::chrono::milliseconds(500),
                          record::parse_thread_priority(o.writer_priority));
  sink.start();

  // --rt-priority: the readers' delivery threads (created below, after the writer thread)
  // run SCHED_FIFO, so a pipeline at real-time priority does not starve the copy out of
  // the loan past the frame writer's four-frame pool; the writer thread stays normal.
  if (o.rt_priority > 0) rt::apply_realtime({.fifo_priority = o.rt_priority}, log);
  rt::Node node(node_options, log);
  Recording r;
  for (const auto& [topic, channel] : channel_ids) {
    const TopicInfo& i = *record::find_topic(topic);
    r.taps.push_back(record::with_type(i.kind, [&](auto t) -> std::unique_ptr<record::TapBase> {
      using PST = typename decltype(t)::type;
      return std::make_unique<record::Tap<PST>>(node, i, channel, queue, o.frame_every);
    }));
  }
  node.start_diagnostics();
  r.started_ns = common::monotonic_ns();
  // Scripts and tests start the pipeline once every reader exists.
  if (cli.has("ready-file") && !std::ofstream(cli.get("ready-file")).good()) {
    throw std::runtime_error("cannot write --ready-file " + cli.get("ready-file"));
  }
  log.info("recording %zu topics of domain %d into %s", r.taps.size(), node_options.domain_id,
           o.out.c_str());
  const auto deadline = r.started_ns + static_cast<std::uint64_t>(o.duration_s * 1e9);
  while (!shutdown.requested()) {
    if (o.duration_s > 0 && common::monotonic_ns() >= deadline) break;
    shutdown.wait_for(std::chrono::milliseconds(50));
  }
  if (!sink.priority_error().empty()) {
    log.warn("writer thread stays at normal priority (--writer-priority %s): %s",
             o.writer_priority.c_str(), sink.priority_error().c_str());
  }
  for (auto& t : r.taps) t->stop();
  r.stopped_ns = common::monotonic_ns();
  sink.stop();
  node.publish_diagnostics();
  writer.close();
  print_report(o, r, writer, queue, sink, cli.has("json"));
  return sink.error().empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  rt::ShutdownSignal shutdown;
  common::Cli cli("tweezers-record",
                  "Records the domain's topics into an MCAP file (IDL schemas, CDR messages), "
                  "as an observer that never makes the pipeline wait.");
  rt::add_node_options(cli, "record", "");
  cli.option("out", "FILE.mcap", "the MCAP file to write (replaced)")
      .option("topics", "T1,T2", "topics to record (default: every topic of the pipeline)")
      .option("duration", "S", "stop after S seconds (0: at SIGINT/SIGTERM)", "0")
      .option("frames", "MODE", "camera/frame: all, every:N (frame_seq % N == 0) or none", "all")
      .option("compression", "C",
              "chunk compression: auto (none when every frame is recorded, else lz4), lz4, "
              "zstd or none",
              "auto")
      .option("chunk-kib", "KIB", "close a chunk at this many KiB of records", "8192")
      .option("queue-frames", "N", "frames the queue to the writer thread holds", "64")
      .option("rt-priority", "P",
              "SCHED_FIFO priority of the readers' delivery threads (0: normal)", "0")
      .option("writer-priority", "P",
              "the writer thread's scheduling: auto (SCHED_IDLE, normal while the queue backs "
              "up), idle (SCHED_IDLE), nice:N or normal",
              "auto")
      .flag("crc", "compute the chunk and data section CRC-32s (default: 0, not computed)")
      .option("io", "direct|buffered",
              "direct: O_DIRECT from aligned staging buffers, no page cache (buffered where "
              "the file system refuses it; the report says which ran); buffered: through the "
              "page cache",
              "direct")
      .option("ready-file", "FILE", "created once every reader exists (for scripts)")
      .flag("json", "print the report as JSON")
      .epilog(
          "Exit codes: 0 recorded (drops are reported, not failures), 1 could not write or "
          "set up, 2 usage error.\nExample: tweezers-record --domain 12 --out run.mcap "
          "--duration 60");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("record");
  return common::run_main(log, [&]() -> int {
    rt::configure_logger(cli, log);
    return run(cli, log, shutdown);
  });
}
