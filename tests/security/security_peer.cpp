// The other processes of the security tests: a participant with a given security
// directory and identity (or none) that tries to publish or read hand/joint_command.
//   security_peer write-command DOMAIN DIR|- IDENTITY MARKER
//       writes a command every 5 ms, frame_seq = MARKER * 1000000 + i, until SIGTERM
//   security_peer read-command DOMAIN DIR|- IDENTITY MARKER
//       counts the commands it receives with that MARKER (and the others) until SIGTERM
// Prints "ready" once its entity exists and, at SIGTERM, "wrote N" or "received N other M".
// Exit: 0 after SIGTERM, 3 when DDS refused the writer or reader (no permission),
// 4 when the participant itself could not be made, 2 for bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;

namespace {

void say(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!((mode == "write-command" && argc == 6) || (mode == "read-command" && argc == 6))) {
    std::fprintf(stderr,
                 "usage: security_peer write-command DOMAIN DIR|- IDENTITY MARKER\n"
                 "       security_peer read-command DOMAIN DIR|- IDENTITY MARKER\n");
    return 2;
  }
  const std::string dir = argv[3];
  const std::string identity = argv[4];
  tweezers::common::Logger log("security_peer:" + identity);
  tr::NodeOptions options{.name = identity, .domain_id = std::atoi(argv[2])};
  options.deadlines.camera_rate_hz = 0.0;  // no deadlines: the test counts samples only
  if (dir != "-") options.security = {.dir = dir, .identity = identity};

  std::optional<tr::Node> node;
  try {
    node.emplace(options, log);
  } catch (const std::exception& e) {
    say(std::string("participant refused: ") + e.what());
    return 4;
  }
  const unsigned long long marker = std::strtoull(argv[5], nullptr, 10);
  try {
    if (mode == "write-command") {
      auto out = node->make_writer<msgs::JointCommandPubSubType>(tr::topics::kJointCommand,
                                                                 tr::Role::kCommand);
      say("ready");
      msgs::JointCommand c;
      c.count(11);
      unsigned long long i = 0;
      while (!shutdown.wait_for(std::chrono::milliseconds(5))) {
        c.seq(i);
        c.trace().frame_seq(marker * 1000000ULL + i);
        c.qdot_d()[0] = 1.0;  // a command that would move the slider
        if (out.write(c)) ++i;
      }
      say("wrote " + std::to_string(i) + " matched " + std::to_string(out.matched()));
      return 0;
    }
    auto in = node->make_reader<msgs::JointCommandPubSubType>(tr::topics::kJointCommand,
                                                              tr::Role::kCommand);
    say("ready");
    unsigned long long received = 0;
    unsigned long long other = 0;
    msgs::JointCommand c;
    while (!shutdown.requested()) {
      if (!in.wait(std::chrono::milliseconds(50))) continue;
      while (in.take(c)) ++(c.trace().frame_seq() / 1000000ULL == marker ? received : other);
    }
    say("received " + std::to_string(received) + " other " + std::to_string(other));
    return 0;
  } catch (const tr::RuntimeError& e) {
    say(std::string("refused: ") + e.what());
    return 3;
  }
}
