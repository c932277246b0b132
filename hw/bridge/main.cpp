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

    // Per-period scratch, allocated once.
    msgs::JointCommand cmd_msg;
    msgs::EStop estop_msg;
    msgs::JointState state_msg;
    hw::safety::CommandInput input;
    msgs::Trace accepted_trace;  // of the newest accepted command
    std::uint64_t accepted_seq = 0;
    msgs::Trace applied_trace;  // of the command last sent to the controller
    std::uint64_t applied_seq = 0;
    std::uint64_t state_seq = 0;
    hw::safety::Lifecycle reported = sup.lifecycle();

    runtime::apply_realtime({.fifo_priority = config.fifo_priority,
                             .cpu = config.cpu,
                             .lock_memory = config.lock_memory},
                            log);
    loop.run([&] { return !shutdown.requested(); },
             [&](std::uint64_t now) {
               const int fresh = link.receive(now);
               while (estops.take(estop_msg)) {
                 if (estop_msg.engage()) {
                   sup.engage_estop();
                 } else {
                   sup.rearm();
                 }
               }
               while (commands.take(cmd_msg)) {
                 hw::bridge::to_command_input(cmd_msg, input);
                 if (sup.submit(input, now) == hw::safety::Event::kAccepted) {
                   accepted_trace = cmd_msg.trace();
                   accepted_seq = input.seq;
                 }
               }
               if (link.send(now)) {
                 const std::uint64_t src = link.last_tick().source_seq;
                 if (src != 0 && src != applied_seq && src == accepted_seq) {
                   applied_trace = accepted_trace;
                   applied_trace.applied_ns(link.last_send_ns());
                   applied_seq = src;
                 }
               }
               if (fresh > 0) {
                 hw::bridge::to_joint_state(link.state(), ++state_seq, link.state_rx_ns(),
                                            applied_trace, state_msg);
                 states.write(state_msg);
               }
               counters.update(sup, link);
               if (sup.lifecycle() != reported) {
                 reported = sup.lifecycle();
                 if (reported == hw::safety::Lifecycle::kFault) {
                   log.error("controller silent for %.0f ms: fault, holding, probing with backoff",
                             static_cast<double>(config.safety.reply_timeout_ns) / 1e6);
                 } else {
                   log.info("lifecycle: %s", hw::safety::to_string(reported));
                 }
               }
             });

    // A last hold, so the controller does not wait for its watchdog.
    sup.deactivate();
    link.send(common::monotonic_ns());
    counters.update(sup, link);
    node.publish_diagnostics();
    if (cli.has("json")) std::printf("%s\n", summary_json(sup, link, loop.stats()).c_str());
    return 0;
  });
}
