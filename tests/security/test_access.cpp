// DDS Security across processes: only the servo's identity gets hand/joint_command to
// the sim's reader; a valid identity without the permission, a forged permissions
// document, a certificate from another CA and a participant without security get none
// through, and cannot read the servo's commands either.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/child_process.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "security_dirs.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using security_test::Dirs;

namespace {

// A security_peer whose output goes to a file; stop() ends it and reads what it said.
class Peer {
 public:
  Peer(const std::string& label, std::vector<std::string> args) : label_(label) {
    out_path_ = security_test::fresh_dir("peer_" + label + ".log");
    const int fd = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot write " + out_path_);
    args.insert(args.begin(), SECURITY_PEER);
    pid_ = tweezers::common::spawn_process(args, {.stdout_fd = fd});
    ::close(fd);
  }
  ~Peer() { stop(); }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  std::string output() const {
    std::ifstream in(out_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // True once the peer said whether its entity exists (or why not).
  bool settled() const {
    const std::string o = output();
    return o.find("ready") != std::string::npos || o.find("refused") != std::string::npos;
  }
  // SIGTERM, then the exit code; SIGKILL after 20 s (-1: it hung or died by a signal).
  int stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      pid_t r = 0;
      for (int i = 0; i < 400 && (r = ::waitpid(pid_, &status, WNOHANG)) == 0; ++i)
        std::this_thread::sleep_for(50ms);
      if (r == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        hung_ = true;
      }
      exit_code_ = !hung_ && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      pid_ = -1;
    }
    return exit_code_;
  }
  bool hung() const { return hung_; }
  // The number after "wrote " or "received " in the peer's last words.
  long long count(const std::string& word) const {
    const std::string o = output();
    const auto at = o.find(word + " ");
    return at == std::string::npos ? -1 : std::atoll(o.c_str() + at + word.size() + 1);
  }
  const std::string& label() const { return label_; }

 private:
  std::string label_;
  std::string out_path_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
  bool hung_ = false;
};

// The figures for bench/README.md: what each writer wrote and the sim got (by marker),
// and what each listener heard of the servo's commands.
void print_figures(Peer& servo, const std::vector<std::pair<Peer*, unsigned long long>>& writers,
                   const std::vector<Peer*>& listeners,
                   std::map<unsigned long long, long long>& received) {
  std::printf("security figures: servo wrote %lld, sim received %lld\n", servo.count("wrote"),
              received[1]);
  std::printf("security figures: monitor (no permission): writer refused by DDS\n");
  for (const auto& [p, marker] : writers) {
    std::printf("security figures: %s wrote %lld, sim received %lld\n", p->label().c_str(),
                p->count("wrote"), received[marker]);
  }
  for (Peer* p : listeners) {
    std::printf("security figures: %s received %lld of the servo's commands\n", p->label().c_str(),
                p->count("received"));
  }
}

}  // namespace

TEST(Security, OnlyTheServoGetsCommandsToTheSim) {
  const Dirs dirs = security_test::make_dirs();
  const std::string domain = std::to_string(security_test::test_domain());

  tweezers::common::Logger log("test_security");
  tr::NodeOptions sim_options{.name = "sim", .domain_id = std::stoi(domain)};
  sim_options.deadlines.camera_rate_hz = 0.0;
  sim_options.security = {.dir = dirs.legit};
  tr::Node sim(sim_options, log);
  auto commands =
      sim.make_reader<msgs::JointCommandPubSubType>(tr::topics::kJointCommand, tr::Role::kCommand);

  std::map<unsigned long long, long long> received;  // marker -> commands
  msgs::JointCommand c;
  auto drain = [&](std::chrono::milliseconds for_at_most) {
    if (!commands.wait(for_at_most)) return;
    while (commands.take(c)) ++received[c.trace().frame_seq() / 1000000ULL];
  };

  // Markers 1-5 tell whose command the sim's reader got. The servo first, until its
  // commands arrive (handshakes take a while on a loaded machine).
  Peer servo("servo", {"write-command", domain, dirs.legit, "servo", "1"});
  auto give_up = std::chrono::steady_clock::now() + 60s;
  while (received[1] == 0 && std::chrono::steady_clock::now() < give_up) drain(100ms);
  ASSERT_GT(received[1], 0) << "the servo's commands never reached the sim\n" << servo.output();

  // Then the intruders, and two that try to listen to the servo's commands (they do get
  // what their own kind writes: the rogue CA's servo, the unsecured intruder).
  Peer no_permission("monitor", {"write-command", domain, dirs.legit, "monitor", "2"});
  Peer forged("forged_monitor", {"write-command", domain, dirs.forged, "monitor", "3"});
  Peer other_ca("rogue_servo", {"write-command", domain, dirs.rogue, "servo", "4"});
  Peer unsecured("unsecured", {"write-command", domain, "-", "intruder", "5"});
  Peer listen_other_ca("rogue_sim", {"read-command", domain, dirs.rogue, "sim", "1"});
  Peer listen_unsecured("eavesdropper", {"read-command", domain, "-", "eavesdropper", "1"});
  std::vector<Peer*> all = {&servo,     &no_permission,   &forged,          &other_ca,
                            &unsecured, &listen_other_ca, &listen_unsecured};
  auto everyone_settled = [&] {
    for (const Peer* p : all)
      if (!p->settled()) return false;
    return true;
  };
  give_up = std::chrono::steady_clock::now() + 60s;
  while (!everyone_settled() && std::chrono::steady_clock::now() < give_up) drain(100ms);
  // 5 s in which every intruder has its chance (unsecured discovery takes well under 1 s),
  // while the servo's commands must keep arriving.
  const long long servo_before = received[1];
  const auto window_end = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < window_end) drain(100ms);
  EXPECT_GT(received[1], servo_before) << "the servo's commands stopped during the intrusions";

  for (Peer* p : all) p->stop();
  EXPECT_EQ(no_permission.stop(), 3)
      << "the monitor's writer on hand/joint_command must be refused\n"
      << no_permission.output();
  for (Peer* p : {&servo, &forged, &other_ca, &unsecured, &listen_other_ca, &listen_unsecured}) {
    EXPECT_EQ(p->stop(), 0) << p->label() << (p->hung() ? " hung at SIGTERM" : "") << ":\n"
                            << p->output();
  }
  EXPECT_EQ(received[2], 0);
  EXPECT_EQ(received[3], 0) << "forged permissions got commands through";
  EXPECT_EQ(received[4], 0) << "a certificate from another CA got commands through";
  EXPECT_EQ(received[5], 0) << "an unsecured participant got commands through";
  for (Peer* p : {&forged, &other_ca, &unsecured}) {
    EXPECT_GT(p->count("wrote"), 0) << p->label() << " did not even try:\n" << p->output();
  }
  EXPECT_EQ(listen_other_ca.count("received"), 0) << listen_other_ca.output();
  EXPECT_EQ(listen_unsecured.count("received"), 0) << listen_unsecured.output();

  print_figures(servo, {{&forged, 3}, {&other_ca, 4}, {&unsecured, 5}},
                {&listen_other_ca, &listen_unsecured}, received);
}

// Local access control: who may create which writer.
TEST(Security, OnlyServoPublishesCommandsOnlySimAndBridgePublishState) {
  const std::string dir = security_test::fresh_dir("perm");
  security_test::make_security(dir);
  tweezers::common::Logger log("test_security");
  auto node = [&](const std::string& identity) {
    tr::NodeOptions o{.name = identity, .domain_id = security_test::test_domain() + 1};
    o.deadlines.camera_rate_hz = 0.0;
    o.security = {.dir = dir};
    return std::make_unique<tr::Node>(o, log);
  };
  const auto command = [](tr::Node& n) {
    n.make_writer<msgs::JointCommandPubSubType>(tr::topics::kJointCommand, tr::Role::kCommand);
  };
  const auto state = [](tr::Node& n) {
    n.make_writer<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  };
  {
    auto servo = node("servo");
    EXPECT_NO_THROW(command(*servo));
    EXPECT_THROW(state(*servo), tr::RuntimeError);
  }
  for (const char* id : {"sim", "hw_bridge"}) {
    auto n = node(id);
    EXPECT_NO_THROW(state(*n)) << id;
    EXPECT_THROW(command(*n), tr::RuntimeError) << id;
  }
  for (const char* id : {"tracker", "monitor", "trials", "frame_grabber", "operator"}) {
    auto n = node(id);
    EXPECT_THROW(command(*n), tr::RuntimeError) << id;
    EXPECT_THROW(state(*n), tr::RuntimeError) << id;
  }
  // The bridge and the sim may read commands; the tracker may not.
  EXPECT_NO_THROW(node("hw_bridge")
                      ->make_reader<msgs::JointCommandPubSubType>(tr::topics::kJointCommand,
                                                                  tr::Role::kCommand));
  EXPECT_THROW(node("tracker")->make_reader<msgs::JointCommandPubSubType>(tr::topics::kJointCommand,
                                                                          tr::Role::kCommand),
               tr::RuntimeError);
}
