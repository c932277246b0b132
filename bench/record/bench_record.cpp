// Recorder throughput: 1280x1024 mono8 frames (1.31 MB of CDR each) offered at a fixed
// rate to the recorder's own path (a queue slot filled by one copy, as a delivery thread
// copies a frame out of its loan; the writer thread; chunks compressed and written), for
// a while, then: MB/s and frames/s written, frames dropped (no free slot), and the
// process's CPU time per frame. DDS delivery is not in it: tweezers-record adds one
// data-sharing take per frame on top.
//
//   bench_record --out /dev/shm/bench.mcap --fps 500 --seconds 5 [--compression lz4]
//                [--content sim|noise] [--queue-frames 64] [--crc]
//                [--writer-priority auto|idle|nice:N|normal] [--io direct|buffered] [--json]
//
// CPU is also split by thread: the offering thread (its copy into the slot stands for
// the delivery thread's) and the writer thread (chunks, writev, the kernel's copy).
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "services/record/mcap_writer.hpp"
#include "services/record/record_queue.hpp"
#include "services/record/record_sink.hpp"
#include "services/record/thread_priority.hpp"

namespace rec = tweezers::record;
using tweezers::common::monotonic_ns;

namespace {

constexpr std::size_t kFrameCdr = 4 + 48 + 8 + 4 + 12 + 1310720;

// A frame as a sim renders it (dark background, a bright disc, sensor noise) or pure
// noise (the worst case for compression).
std::vector<std::uint8_t> make_frame(const std::string& content) {
  std::vector<std::uint8_t> f(kFrameCdr, 0);
  f[1] = 0x01;  // CDR_LE
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(0, content == "noise" ? 255 : 6);
  constexpr std::size_t kPixels = 4 + 72;  // encapsulation + the header fields
  for (std::size_t i = kPixels; i < f.size(); ++i) {
    const auto px = static_cast<long>(i - kPixels), x = px % 1280 - 640, y = px / 1280 - 512;
    const bool disc = x * x + y * y < 900;
    f[i] = static_cast<std::uint8_t>((disc ? 200 : 20) + noise(rng));
  }
  return f;
}

double cpu_seconds(int who = RUSAGE_SELF) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// Offers frames copies of frame, the i-th at t0 + i * period, as a delivery thread
// would; returns how many found no free slot (dropped).
std::uint64_t offer_frames(rec::RecordQueue& queue, const std::vector<std::uint8_t>& frame,
                           std::uint16_t channel, std::uint64_t frames, std::uint64_t period,
                           std::uint64_t t0) {
  std::uint64_t dropped = 0;
  for (std::uint64_t i = 0; i < frames; ++i) {
    tweezers::common::sleep_until_ns(t0 + i * period);
    rec::Slot* s = queue.acquire(true);
    if (s == nullptr) {
      ++dropped;
      continue;
    }
    std::memcpy(s->data.data(), frame.data(), frame.size());
    s->size = frame.size();
    s->channel = channel;
    s->sequence = static_cast<std::uint32_t>(i);
    s->log_time = s->publish_time = monotonic_ns();
    queue.commit(s);
  }
  return dropped;
}

int usage_error(const char* what) {
  std::fprintf(stderr, "bench_record: %s\n", what);
  return 2;
}

rec::WriterOptions writer_options(const tweezers::common::Cli& cli, std::size_t queue_frames) {
  rec::WriterOptions wo;
  wo.compression = rec::parse_compression(cli.get("compression"));
  wo.crc = cli.has("crc");
  wo.io = cli.get("io") == "direct" ? rec::FileIo::kDirect : rec::FileIo::kBuffered;
  wo.max_borrowed = std::max<std::size_t>(1, queue_frames / 2);
  return wo;
}

}  // namespace

int main(int argc, char** argv) {
  tweezers::common::Cli cli("bench_record", "tweezers-record's write path at a fixed frame rate");
  cli.option("out", "FILE", "where to write (tmpfs: /dev/shm/...; disk: a path on it)")
      .option("fps", "HZ", "frames offered per second", "500")
      .option("seconds", "S", "how long to offer them", "5")
      .option("compression", "C", "lz4, zstd or none", "lz4")
      .option("content", "KIND", "sim (compressible) or noise", "sim")
      .option("queue-frames", "N", "queue slots for frames", "64")
      .option("writer-priority", "P", "the writer thread's: auto, idle, nice:N or normal", "auto")
      .flag("crc", "compute the chunk and data section CRCs")
      .option("io", "direct|buffered", "O_DIRECT or the page cache (tweezers-record --io)",
              "direct")
      .flag("keep", "keep the file")
      .flag("json", "print JSON");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  const double fps = cli.get_double("fps"), seconds = cli.get_double("seconds");
  if (!(fps > 0 && seconds > 0)) return usage_error("--fps and --seconds must be positive");
  const std::vector<std::uint8_t> frame = make_frame(cli.get("content"));
  if (const std::string io = cli.get("io"); io != "direct" && io != "buffered") {
    return usage_error("--io must be direct or buffered");
  }
  const auto queue_frames = static_cast<std::size_t>(cli.get_int("queue-frames"));
  const rec::WriterOptions wo = writer_options(cli, queue_frames);
  rec::McapWriter writer(cli.get("out"), wo);
  const auto schema = writer.add_schema("tweezers::msgs::Frame", "omgidl", "struct Frame {};");
  const auto channel = writer.add_channel(schema, "camera/frame", "cdr");
  rec::RecordQueue queue(queue_frames, kFrameCdr, 4, 64);
  rec::RecordSink sink(writer, queue, std::chrono::milliseconds(500),
                       rec::parse_thread_priority(cli.get("writer-priority")));
  sink.start();

  const auto frames = static_cast<std::uint64_t>(fps * seconds);
  const auto period = static_cast<std::uint64_t>(1e9 / fps);
  const double cpu0 = cpu_seconds();
  const double offer_cpu0 = cpu_seconds(RUSAGE_THREAD);
  const std::uint64_t t0 = monotonic_ns();
  const std::uint64_t dropped = offer_frames(queue, frame, channel, frames, period, t0);
  const std::uint64_t offered_ns = monotonic_ns() - t0;
  const double offer_cpu = cpu_seconds(RUSAGE_THREAD) - offer_cpu0;
  sink.stop();
  writer.close();
  const double wall = static_cast<double>(monotonic_ns() - t0) * 1e-9;
  const double cpu = cpu_seconds() - cpu0;
  const std::uint64_t written = sink.written();
  const double mb = static_cast<double>(written) * static_cast<double>(kFrameCdr) / 1e6;
  tweezers::common::JsonWriter j;
  j.begin_object();
  j.key("fps_offered").value(fps).key("frames_offered").value(frames);
  j.key("frames_written").value(written).key("frames_dropped").value(dropped);
  j.key("write_error").value(sink.error());
  j.key("mb_per_s").value(mb / wall).key("frames_per_s").value(static_cast<double>(written) / wall);
  j.key("file_mb").value(static_cast<double>(writer.stats().bytes) / 1e6);
  const auto per_frame = [&](double s) {
    return written ? s / static_cast<double>(written) * 1e6 : 0.0;
  };
  j.key("cpu_us_per_frame").value(per_frame(cpu));
  j.key("offer_cpu_us_per_frame").value(per_frame(offer_cpu));
  j.key("writer_cpu_us_per_frame").value(per_frame(cpu - offer_cpu));
  j.key("io").value(rec::file_io_name(writer.io()));
  j.key("crc").value(wo.crc).key("writer_priority").value(cli.get("writer-priority"));
  j.key("priority_error").value(sink.priority_error());
  j.key("priority_raises").value(sink.priority_raises());
  j.key("offer_s").value(static_cast<double>(offered_ns) * 1e-9).key("wall_s").value(wall);
  j.key("queue_peak").value(static_cast<std::uint64_t>(queue.stats().max_in_use_large));
  j.end_object();
  if (cli.has("json")) {
    std::puts(j.str().c_str());
  } else {
    std::printf(
        "%.0f fps offered: %llu written, %llu dropped, %.1f MB/s, %.1f frames/s, "
        "%.0f us CPU/frame (offer %.0f, writer %.0f), file %.1f MB\n",
        fps, static_cast<unsigned long long>(written), static_cast<unsigned long long>(dropped),
        mb / wall, static_cast<double>(written) / wall, per_frame(cpu), per_frame(offer_cpu),
        per_frame(cpu - offer_cpu), static_cast<double>(writer.stats().bytes) / 1e6);
  }
  if (!cli.has("keep")) std::remove(cli.get("out").c_str());
  return sink.error().empty() ? 0 : 1;
}
