// tweezers-topic: ros2 topic's list, echo and hz for the pipeline's topics, and delay, the
// per-hop latency from the Trace stamps. echo, hz and delay read a live domain or, with
// --file, a recording made by tweezers-record.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "common/cli.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"
#include "services/record/catalog.hpp"
#include "services/topic/discovery.hpp"
#include "services/topic/msg_json.hpp"
#include "services/topic/sources.hpp"
#include "services/topic/topic_stats.hpp"
#include "services/topic/trace_of.hpp"

namespace {

using namespace tweezers;
namespace rt = tweezers::runtime;

int list_topics(const common::Cli& cli) {
  const rt::NodeOptions o = rt::node_options(cli);
  const auto topics = topic::discover_topics(o.domain_id, o.qos_file, cli.get_double("wait"));
  if (cli.has("json")) {
    common::JsonWriter j;
    j.begin_array();
    for (const auto& t : topics) {
      j.begin_object();
      j.key("topic").value(t.topic);
      j.key("types").array(t.types);
      j.key("writers").array(t.writers);
      j.key("readers").array(t.readers);
      j.end_object();
    }
    j.end_array();
    std::puts(j.str().c_str());
    return 0;
  }
  for (const auto& t : topics) {
    std::string types;
    for (const auto& ty : t.types) types += (types.empty() ? "" : ", ") + ty;
    std::printf("%s [%s]\n", t.topic.c_str(), types.c_str());
    std::string w, r;
    for (const auto& n : t.writers) w += (w.empty() ? "" : ", ") + n;
    for (const auto& n : t.readers) r += (r.empty() ? "" : ", ") + n;
    std::printf("  writers (%zu): %s\n  readers (%zu): %s\n", t.writers.size(), w.c_str(),
                t.readers.size(), r.c_str());
  }
  return 0;
}

void save_image(const msgs::Frame& f, const std::string& path) {
  const cv::Mat img(f.height(), f.width(), CV_8UC1, const_cast<std::uint8_t*>(f.data().data()));
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

void print_hz(const topic::PeriodStats& s, bool json) {
  if (json) {
    common::JsonWriter j;
    j.begin_object().key("samples").value(s.samples()).key("rate_hz").value(s.rate_hz());
    j.key("min_ms").value(s.min_ms()).key("max_ms").value(s.max_ms());
    j.key("mean_ms").value(s.mean_ms()).key("std_ms").value(s.std_ms()).end_object();
    std::puts(j.str().c_str());
    return;
  }
  std::printf("average rate: %.3f Hz\n\tmin: %.3f ms max: %.3f ms std dev: %.4f ms window: %llu\n",
              s.rate_hz(), s.min_ms(), s.max_ms(), s.std_ms(),
              static_cast<unsigned long long>(s.samples()));
  std::fflush(stdout);
}

void print_delay(const topic::DelayStats& d, bool json) {
  common::JsonWriter j;
  if (json) j.begin_object();
  for (const auto& r : d.rows()) {
    if (json) {
      j.key(r.hop).begin_object().key("n").value(r.n).key("mean_us").value(r.mean_us);
      j.key("p50_us").value(r.p50_us).key("p99_us").value(r.p99_us).key("max_us").value(r.max_us);
      j.end_object();
    } else {
      std::printf("%-11s n %7llu  mean %9.1f us  p50 %9.1f us  p99 %9.1f us  max %9.1f us\n",
                  r.hop.c_str(), static_cast<unsigned long long>(r.n), r.mean_us, r.p50_us,
                  r.p99_us, r.max_us);
    }
  }
  if (json) std::puts(j.end_object().str().c_str());
  std::fflush(stdout);
}

// Runs one of echo, hz, delay over the chosen source for sample type PST.
template <class PST>
int run_on(const std::string& verb, const record::TopicInfo& t, const common::Cli& cli,
           common::Logger& log, rt::ShutdownSignal& shutdown) {
  using Sample = typename PST::type;
  const long long count = cli.get_int("count");
  const bool json = cli.has("json");
  const bool live = !cli.has("file");
  const std::string image = cli.get_or("image", "");
  long long seen = 0;
  topic::PeriodStats hz;
  topic::DelayStats delay;
  std::uint64_t last_print = 0;
  const auto on_sample = [&](const Sample& s, std::uint64_t t_ns) {
    ++seen;
    if (verb == "echo") {
      std::puts(topic::json_line(s).c_str());
      if constexpr (std::is_same_v<Sample, msgs::Frame>) {
        if (!image.empty()) save_image(s, image);
      }
    } else if (verb == "hz") {
      hz.add(t_ns);
    } else if (const msgs::Trace* tr = topic::trace_of(s)) {
      delay.add(topic::hops_of(tr->exposure_ns(), tr->frame_pub_ns(), tr->features_pub_ns(),
                               tr->command_pub_ns(), tr->applied_ns()));
    }
    if (live && verb != "echo" && t_ns - last_print > 1'000'000'000ULL) {
      last_print = t_ns;
      if (verb == "hz" && hz.samples() > 1) print_hz(hz, false);
      if (verb == "delay") print_delay(delay, false);
    }
    return count <= 0 || seen < count;
  };
  topic::SourceEnd end;
  if (live) {
    rt::NodeOptions o = rt::node_options(cli);
    o.deadlines.camera_rate_hz = 0.0;
    rt::Node node(o, log);
    end = topic::live_samples<PST>(node, t, shutdown, cli.get_double("duration"), on_sample);
  } else {
    end = topic::file_samples<PST>(cli.get("file"), t, on_sample);
  }
  if (verb == "hz") print_hz(hz, json);
  if (verb == "delay") print_delay(delay, json);
  if (end.undecodable > 0) {
    log.warn("%llu samples did not decode as %s", static_cast<unsigned long long>(end.undecodable),
             t.type_name);
  }
  if (end.corrupt) {
    log.error("%s", end.problem.c_str());
    return 1;
  }
  if (!end.problem.empty()) log.warn("%s", end.problem.c_str());
  return 0;
}

int run(const common::Cli& cli, common::Logger& log, rt::ShutdownSignal& shutdown) {
  const auto& pos = cli.positionals();
  if (pos.empty()) throw common::CliError("give a verb: list, echo, hz or delay");
  const std::string verb = pos[0];
  if (verb == "list") return list_topics(cli);
  if (verb != "echo" && verb != "hz" && verb != "delay") {
    throw common::CliError("unknown verb '" + verb + "' (list, echo, hz or delay)");
  }
  if (pos.size() != 2) throw common::CliError(verb + " takes one TOPIC");
  const record::TopicInfo* t = record::find_topic(pos[1]);
  if (t == nullptr) throw common::CliError("unknown topic '" + pos[1] + "'");
  if (verb == "delay" &&
      (t->kind != record::TopicKind::kFrame && t->kind != record::TopicKind::kFeatures &&
       t->kind != record::TopicKind::kJointCommand && t->kind != record::TopicKind::kServoStatus &&
       t->kind != record::TopicKind::kJointState)) {
    throw common::CliError("delay needs a topic that carries a Trace, not '" + pos[1] + "'");
  }
  return record::with_type(t->kind, [&](auto type) {
    return run_on<typename decltype(type)::type>(verb, *t, cli, log, shutdown);
  });
}

}  // namespace

int main(int argc, char** argv) {
  rt::ShutdownSignal shutdown;
  common::Cli cli("tweezers-topic",
                  "Looks at the pipeline's topics as ros2 topic does: list, echo TOPIC (JSON "
                  "lines), hz TOPIC, and delay TOPIC (per-hop latency from the Trace stamps).");
  rt::add_node_options(cli, "topic", "");
  cli.positional("VERB", "list | echo TOPIC | hz TOPIC | delay TOPIC")
      .positional("TOPIC", "camera/frame, vision/features, hand/joint_state, ...")
      .option("file", "FILE.mcap", "echo/hz/delay: read a recording instead of the domain")
      .option("count", "N", "echo/hz/delay: stop after N samples (0: no limit)", "0")
      .option("duration", "S", "live: stop after S seconds (0: at Ctrl-C)", "0")
      .option("wait", "S", "list: how long to listen to discovery", "2")
      .option("image", "FILE.png", "echo camera/frame: also write the frame's pixels as PNG")
      .flag("json", "list, hz, delay: print JSON")
      .epilog(
          "Times: live samples are stamped when taken; a file's, with their log time "
          "(the writer's own stamp).\nExit codes: 0 ok (also a recording cut short, read up to its "
          "last complete chunk, with a warning), 1 failure or a corrupt file, 2 usage error.\n"
          "Example: tweezers-topic hz camera/frame --file run.mcap");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("topic");
  return common::run_main(log, [&]() -> int {
    rt::configure_logger(cli, log);
    return run(cli, log, shutdown);
  });
}
