// tweezers-hw-bridge: hand/joint_command -> (safety) -> UDP actuator controller ->
// hand/joint_state, at the control rate. The safety rules live in hw/safety, the UDP
// side in hw/link; this file only wires them to DDS topics.
#include <chrono>
#include <cstdio>
#include <exception>

#include "common/cli.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/bridge/diagnostics.hpp"
#include "hw/bridge/messages.hpp"
#include "hw/link/controller_link.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/loop.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"

namespace {

using namespace tweezers;

std::string summary_json(const hw::safety::Supervisor& sup, const hw::link::ControllerLink& link,
                         const runtime::LoopStats& loop) {
  common::JsonWriter j;
  j.begin_object();
  j.key("lifecycle").value(hw::safety::to_string(sup.lifecycle()));
  j.key("estop_latched").value(sup.estop_latched());
  j.key("loop_iterations").value(loop.iterations());
  j.key("loop_overruns").value(loop.overruns());
  j.key("loop_lateness_p99_us").value(loop.lateness_percentile_us(0.99));
  j.key("events").begin_object();
  for (std::size_t i = 0; i < hw::safety::kEventCount; ++i) {
    j.key(hw::safety::to_string(static_cast<hw::safety::Event>(i))).value(sup.counters().all()[i]);
  }
  j.end_object();
  const auto& c = link.counters();
  j.key("udp").begin_object();
  j.key("sent").value(c.sent);
  j.key("send_errors").value(c.send_errors);
  j.key("states").value(c.states);
  j.key("out_of_order").value(c.out_of_order);
  j.key("foreign").value(c.foreign);
  for (std::size_t i = 1; i < c.rejected.size(); ++i) {
    j.key(hw::protocol::to_string(static_cast<hw::protocol::DecodeError>(i))).value(c.rejected[i]);
  }
  j.end_object();
  j.end_object();
  return j.str();
}

// One period of the bridge: the e-stops and commands that came, the controller's next
// datagram, the joint state, the counters. Its scratch is allocated once, before the loop.
class BridgeCycle {
 public:
  BridgeCycle(hw::safety::Supervisor& sup, hw::link::ControllerLink& link,
              runtime::Reader<msgs::JointCommandPubSubType>& commands,
              runtime::Reader<msgs::EStopPubSubType>& estops,
              runtime::Writer<msgs::JointStatePubSubType>& states,
              hw::bridge::BridgeCounters& counters, const hw::bridge::BridgeConfig& config,
              common::Logger& log)
      : sup_(sup),
        link_(link),
        commands_(commands),
        estops_(estops),
        states_(states),
        counters_(counters),
        config_(config),
        log_(log),
        reported_(sup.lifecycle()) {}

  void step(std::uint64_t now) {
    const int fresh = link_.receive(now);
    note_command_writers(now);
    take_estops();
    take_commands(now);
    if (link_.send(now)) {
      const std::uint64_t src = link_.last_tick().source_seq;
      if (src != 0 && src != applied_seq_ && src == accepted_seq_) {
        applied_trace_ = accepted_trace_;
        applied_trace_.applied_ns(link_.last_send_ns());
        applied_seq_ = src;
      }
    }
    if (fresh > 0) {
      hw::bridge::to_joint_state(link_.state(), ++state_seq_, link_.state_rx_ns(), applied_trace_,
                                 state_msg_);
      states_.write(state_msg_);
    }
    counters_.update(sup_, link_);
    report_lifecycle();
  }

 private:
  // A command writer that matched (a servo started or restarted), and below the first
  // command the bridge takes of each writer's incarnation, are logged with the
  // period's CLOCK_MONOTONIC time, the clock commands are stamped on: so how soon the
  // bridge follows a new servo can be told apart from how soon DDS discovery let it.
  void note_command_writers(std::uint64_t now) {
    const int matched = commands_.health().matched.load(std::memory_order_relaxed);
    if (matched == command_writers_) return;
    if (matched > command_writers_) {
      log_.info("hand/joint_command: %d writers matched at t=%.6f s", matched,
                static_cast<double>(now) / 1e9);
    }
    command_writers_ = matched;
  }

  void take_estops() {
    while (estops_.take(estop_msg_)) {
      if (estop_msg_.engage()) {
        sup_.engage_estop();
      } else {
        sup_.rearm();
      }
    }
  }

  void take_commands(std::uint64_t now) {
    while (commands_.take(cmd_msg_)) {
      hw::bridge::to_command_input(cmd_msg_, input_);
      if (input_.incarnation != heard_incarnation_) {
        heard_incarnation_ = input_.incarnation;
        log_.info("hand/joint_command: first command of incarnation %llu at t=%.6f s",
                  static_cast<unsigned long long>(input_.incarnation),
                  static_cast<double>(now) / 1e9);
      }
      if (sup_.submit(input_, now) == hw::safety::Event::kAccepted) {
        accepted_trace_ = cmd_msg_.trace();
        accepted_seq_ = input_.seq;
      }
    }
  }

  void report_lifecycle() {
    if (sup_.lifecycle() == reported_) return;
    reported_ = sup_.lifecycle();
    if (reported_ == hw::safety::Lifecycle::kFault) {
      log_.error("controller silent for %.0f ms: fault, holding, probing with backoff",
                 static_cast<double>(config_.safety.reply_timeout_ns) / 1e6);
    } else {
      log_.info("lifecycle: %s", hw::safety::to_string(reported_));
    }
  }

  hw::safety::Supervisor& sup_;
  hw::link::ControllerLink& link_;
  runtime::Reader<msgs::JointCommandPubSubType>& commands_;
  runtime::Reader<msgs::EStopPubSubType>& estops_;
  runtime::Writer<msgs::JointStatePubSubType>& states_;
  hw::bridge::BridgeCounters& counters_;
  const hw::bridge::BridgeConfig& config_;
  common::Logger& log_;
  msgs::JointCommand cmd_msg_;
  msgs::EStop estop_msg_;
  msgs::JointState state_msg_;
  hw::safety::CommandInput input_;
  msgs::Trace accepted_trace_;  // of the newest accepted command
  std::uint64_t accepted_seq_ = 0;
  msgs::Trace applied_trace_;  // of the command last sent to the controller
  std::uint64_t applied_seq_ = 0;
  std::uint64_t state_seq_ = 0;
  hw::safety::Lifecycle reported_;
  int command_writers_ = 0;
  std::uint64_t heard_incarnation_ = 0;  // of the latest command taken, whatever its verdict
};

}  // namespace

int main(int argc, char** argv) {
  runtime::ShutdownSignal shutdown;  // before any thread starts
  common::Cli cli("tweezers-hw-bridge",
                  "Bridges hand/joint_command to the actuator controller over UDP "
                  "(hw/PROTOCOL.md) with command safety, and publishes hand/joint_state.");
  // No shared memory by default: the bridge is the last safety layer, and a peer SIGKILLed
  // inside one of Fast DDS's shared-memory locks would otherwise stall its control loop
  // 1 s per write or abort it (runtime/shared_memory.hpp).
  runtime::add_node_options(cli, "hw_bridge", "config/services/hw_bridge.yaml",
                            /*shared_memory=*/false);
  cli.option("controller-port", "N", "override: the controller's UDP port");
  cli.flag("json", "print the final counters as JSON on exit");
  cli.epilog("Stops on SIGINT/SIGTERM (sends a last hold). Exit: 0 ok, 1 error, 2 usage.");
  if (auto rc = cli.parse(argc, argv)) return *rc;

  common::Logger log("hw_bridge");
  return common::run_main(log, [&]() -> int {
    runtime::configure_logger(cli, log);
    hw::bridge::BridgeConfig config = hw::bridge::BridgeConfig::load(cli.get("config"));
    if (cli.has("controller-port")) {
      const long long port = cli.get_int("controller-port");
      if (port < 1 || port > 65535) throw common::CliError("--controller-port: must be 1..65535");
      config.controller_port = static_cast<std::uint16_t>(port);
    }
    hw::safety::Supervisor sup(hw::bridge::make_limits(config), config.safety);
    hw::link::ControllerLink link(
        sup, hw::link::UdpSocket::bind(config.local_host, config.local_port),
        hw::link::Endpoint::resolve(config.controller_host, config.controller_port));

    runtime::Node node(runtime::node_options(cli), log);
    // DDS deadlines come from the runtime's policy (--camera-rate), the same on both
    // sides of each topic; the supervisor enforces its own command deadline on top.
    auto commands = node.make_reader<msgs::JointCommandPubSubType>(runtime::topics::kJointCommand,
                                                                   runtime::Role::kCommand);
    auto estops =
        node.make_reader<msgs::EStopPubSubType>(runtime::topics::kEStop, runtime::Role::kEvents);
    auto states = node.make_writer<msgs::JointStatePubSubType>(runtime::topics::kJointState,
                                                               runtime::Role::kState);
    hw::bridge::BridgeCounters counters(node);
    runtime::PeriodicLoop loop(std::chrono::nanoseconds(config.safety.period_ns));
    node.start_diagnostics(&loop.stats());
    log.info(
        "controller %s, %zu joints, model_hash 0x%08x, %.0f Hz",
        hw::link::Endpoint::resolve(config.controller_host, config.controller_port).str().c_str(),
        sup.limits().joints.size(), sup.limits().model_hash, config.rate_hz);

    BridgeCycle cycle(sup, link, commands, estops, states, counters, config, log);
    runtime::apply_realtime({.fifo_priority = config.fifo_priority,
                             .cpu = config.cpu,
                             .lock_memory = config.lock_memory},
                            log);
    loop.run([&] { return !shutdown.requested(); }, [&](std::uint64_t now) { cycle.step(now); });

    // A last hold, so the controller does not wait for its watchdog.
    sup.deactivate();
    link.send(common::monotonic_ns());
    counters.update(sup, link);
    node.publish_diagnostics();
    if (cli.has("json")) std::printf("%s\n", summary_json(sup, link, loop.stats()).c_str());
    return 0;
  });
}
