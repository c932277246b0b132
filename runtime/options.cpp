#include "runtime/options.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/polled_reader.hpp"

namespace tweezers::runtime {

void add_node_options(common::Cli& cli, const std::string& default_name,
                      const std::string& default_config, bool shared_memory) {
  if (!default_config.empty()) {
    cli.option("config", "FILE", "service configuration (YAML)", default_config);
  }
  cli.option("name", "NAME", "node name in diagnostics and logs", default_name);
  cli.option("domain", "ID", "DDS domain id (default: $TWEEZERS_DOMAIN or 0)");
  cli.option("qos", "FILE",
             "Fast DDS XML QoS profiles (default: $FASTRTPS_DEFAULT_PROFILES_FILE or "
             "config/qos/tweezers.xml)");
  cli.option("log-level", "LEVEL", "debug, info, warn, error or off (default: info)");
  cli.option("camera-rate", "HZ",
             "the deployment's camera rate: topic deadlines derive from it, and the sim and "
             "the servo run at it in real time; 0 = lockstep, no deadlines (default: "
             "$TWEEZERS_CAMERA_RATE_HZ or 1000)");
  add_security_options(cli);
  cli.flag("mlock", "lock all memory (mlockall) so no page fault stalls the control path");
  cli.option("dds-threads", "KIND",
             "scheduling of Fast DDS's own threads in a real-time process: normal (default: "
             "the timer and the transport receive threads run normally; the readers' "
             "data-sharing threads keep the policy either way), receive (the transport receive "
             "threads keep the process's policy, the timer thread runs normally) or realtime "
             "(every thread keeps the policy)",
             "normal");
  cli.option("shared-memory", "yes|no",
             "yes: same-host peers by data-sharing and the SHM transport; no: by loopback UDP "
             "only, so a peer killed while holding one of Fast DDS's shared-memory locks cannot "
             "stall or abort this node",
             shared_memory ? "yes" : "no");
  cli.option("frame-data-sharing", "on|off",
             "off: this node's frame writers publish without data-sharing, so readers in "
             "the same process (a composed tracker) take each frame without a copy and "
             "readers in other processes get it copied once by the shared-memory transport",
             "on");
  cli.option("same-host-udp", "yes|no",
             "no: a reader on this host that shared memory reaches gets no datagram as well "
             "(fewer wake-ups), but a peer killed inside that reader's shared-memory port "
             "lock then cuts it off",
             "yes");
  cli.option("sample-timers", "dds|off",
             "off: no DDS deadline, deadline misses counted from the gaps between samples, "
             "readers track liveliness only where the node asks; dds: deadlines and "
             "liveliness by Fast DDS's timers, restarted on every sample (every process of a "
             "cell the same; default: $TWEEZERS_SAMPLE_TIMERS, else off)");
  cli.multi("poll-reader", "TOPIC@CPU",
            "deliver TOPIC's samples by a thread spinning on CPU instead of the delivery "
            "thread's callback, for a cell that gives that core to the hop: costs the whole "
            "core at 100% (repeatable; default: $TWEEZERS_POLL_READERS, else none)");
  cli.environment("TWEEZERS_DOMAIN", "DDS domain id when --domain is not given")
      .environment("FASTRTPS_DEFAULT_PROFILES_FILE",
                   "Fast DDS XML profiles when --qos is not given")
      .environment("TWEEZERS_LOG_LEVEL", "log level when --log-level is not given")
      .environment("TWEEZERS_CAMERA_RATE_HZ", "camera rate when --camera-rate is not given")
      .environment("TWEEZERS_SAMPLE_TIMERS", "dds or off when --sample-timers is not given")
      .environment("TWEEZERS_POLL_READERS",
                   "TOPIC@CPU[,TOPIC@CPU...] when no --poll-reader is given");
}

namespace {

std::map<std::string, int> poll_readers_option(const common::Cli& cli) {
  std::vector<std::string> items = cli.get_all("poll-reader");
  std::string where = "--poll-reader";
  if (items.empty()) {
    if (const char* env = std::getenv("TWEEZERS_POLL_READERS"); env && *env) {
      where = "$TWEEZERS_POLL_READERS";
      std::string all = env;
      for (std::size_t start = 0; start <= all.size();) {
        const std::size_t comma = std::min(all.find(',', start), all.size());
        items.push_back(all.substr(start, comma - start));
        start = comma + 1;
      }
    }
  }
  try {
    return parse_poll_readers(items, where);
  } catch (const std::invalid_argument& e) {
    throw common::CliError(e.what());
  }
}

}  // namespace

NodeOptions node_options(const common::Cli& cli) {
  NodeOptions o;
  o.name = cli.get("name");
  if (cli.has("domain")) {
    o.domain_id = static_cast<int>(cli.get_int("domain"));
  } else if (const char* env = std::getenv("TWEEZERS_DOMAIN"); env && *env) {
    o.domain_id = static_cast<int>(common::parse_int(env, "$TWEEZERS_DOMAIN"));
  }
  if (o.domain_id < 0 || o.domain_id > 232) {
    throw common::CliError("--domain " + std::to_string(o.domain_id) + " is out of range [0, 232]");
  }
  o.qos_file = cli.get_or("qos", "");
  o.security = security_options(cli);
  o.lock_memory = cli.has("mlock");
  const std::string dds_threads = cli.get("dds-threads");
  if (dds_threads != "normal" && dds_threads != "receive" && dds_threads != "realtime") {
    throw common::CliError("--dds-threads '" + dds_threads +
                           "' is not receive, normal or realtime");
  }
  o.realtime_dds_threads = dds_threads == "realtime";
  o.realtime_receive_threads = dds_threads != "normal";
  const std::string shm = cli.get("shared-memory");
  if (shm != "yes" && shm != "no") {
    throw common::CliError("--shared-memory '" + shm + "' is not yes or no");
  }
  o.shared_memory = shm == "yes";
  const std::string frame_ds = cli.get("frame-data-sharing");
  if (frame_ds != "on" && frame_ds != "off") {
    throw common::CliError("--frame-data-sharing '" + frame_ds + "' is not on or off");
  }
  o.frame_data_sharing = frame_ds == "on";
  const std::string same_host_udp = cli.get("same-host-udp");
  if (same_host_udp != "yes" && same_host_udp != "no") {
    throw common::CliError("--same-host-udp '" + same_host_udp + "' is not yes or no");
  }
  o.same_host_udp = same_host_udp == "yes";
  o.deadlines.camera_rate_hz = 1000.0;
  if (cli.has("camera-rate")) {
    o.deadlines.camera_rate_hz = cli.get_double("camera-rate");
  } else if (const char* env = std::getenv("TWEEZERS_CAMERA_RATE_HZ"); env && *env) {
    o.deadlines.camera_rate_hz = common::parse_double(env, "$TWEEZERS_CAMERA_RATE_HZ");
  }
  if (o.deadlines.camera_rate_hz < 0.0 || o.deadlines.camera_rate_hz > 100000.0) {
    throw common::CliError("--camera-rate must be 0 (no deadlines) or a rate up to 100000 Hz");
  }
  o.poll_readers = poll_readers_option(cli);
  std::string timers = cli.get_or("sample-timers", "");
  const char* timers_env = std::getenv("TWEEZERS_SAMPLE_TIMERS");
  const bool from_env = timers.empty() && timers_env != nullptr && *timers_env;
  if (from_env) timers = timers_env;
  if (!timers.empty() && timers != "dds" && timers != "off") {
    throw common::CliError(std::string(from_env ? "$TWEEZERS_SAMPLE_TIMERS" : "--sample-timers") +
                           " '" + timers + "' is not dds or off");
  }
  o.sample_timers = timers == "dds";
  o.fault = fault_options_from_env();
  return o;
}

void configure_logger(const common::Cli& cli, common::Logger& log) {
  std::string level;
  if (cli.has("log-level")) {
    level = cli.get("log-level");
  } else if (const char* env = std::getenv("TWEEZERS_LOG_LEVEL"); env && *env) {
    level = env;
  }
  if (level.empty()) return;
  const auto parsed = common::parse_log_level(level);
  if (!parsed)
    throw common::CliError("--log-level '" + level +
                           "' is not one of debug, info, warn, error, off");
  log.set_level(*parsed);
}

}  // namespace tweezers::runtime
