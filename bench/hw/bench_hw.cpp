// hw benchmarks: codec and supervisor costs per control period, and the round trip
// bridge -> emulator process -> bridge over loopback UDP (p50/p99 as counters).
#include <benchmark/benchmark.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/provenance_main.hpp"
#include "common/clock.hpp"
#include "common/stats.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/link/controller_link.hpp"
#include "hw/protocol/codec.hpp"
#include "hw/safety/supervisor.hpp"

extern char** environ;

namespace {

using namespace tweezers::hw;

constexpr std::uint32_t kHash = 0x1234ABCD;  // any: both ends are configured below

safety::Limits limits11() {
  safety::Limits l;
  l.model_hash = kHash;
  l.grip_force_max = 12.0;
  for (int i = 0; i < 11; ++i)
    l.joints.push_back({std::string(1, static_cast<char>('a' + i)), -1.0, 1.0, 31.4, 2000.0});
  return l;
}

void BM_EncodeCommand(benchmark::State& state) {
  protocol::CommandDatagram c;
  c.count = 11;
  c.mode = protocol::ControlMode::kVelocity;
  std::array<std::uint8_t, protocol::kMaxDatagramSize> buf{};
  for (auto _ : state) {
    ++c.seq;
    benchmark::DoNotOptimize(protocol::encode(c, buf));
  }
}
BENCHMARK(BM_EncodeCommand);

void BM_DecodeState(benchmark::State& state) {
  protocol::StateDatagram s;
  s.count = 11;
  std::array<std::uint8_t, protocol::kMaxDatagramSize> buf{};
  const std::size_t n = protocol::encode(s, buf);
  protocol::StateDatagram out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(protocol::decode(std::span(buf).first(n), out));
  }
}
BENCHMARK(BM_DecodeState);

void BM_SupervisorSubmitAndTick(benchmark::State& state) {
  safety::Supervisor sup(limits11(), safety::SafetyConfig{});
  protocol::StateDatagram st;
  st.count = 11;
  st.model_hash = kHash;
  std::uint64_t t = 1'000'000'000;
  sup.tick(t);
  sup.on_state(st, t);
  safety::CommandInput c;
  c.count = 11;
  c.model_hash = kHash;
  c.mode = 1;
  c.qdot_d.fill(0.5);
  for (auto _ : state) {
    t += 1'000'000;
    c.seq++;
    c.stamp_ns = t;
    sup.on_state(st, t);
    benchmark::DoNotOptimize(sup.submit(c, t));
    benchmark::DoNotOptimize(sup.tick(t));
  }
}
BENCHMARK(BM_SupervisorSubmitAndTick);

// The emulator as a child process on a free port, as the tests start it.
class Emulator {
 public:
  Emulator() {
    std::vector<std::string> args = {
        TWEEZERS_HW_EMULATOR, "--config", TWEEZERS_HW_EMULATOR_CONFIG, "--port", "0", "--json",
        "--log-level",        "warn"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("cannot start " + args[0]);
    }
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    std::string line;
    char ch = 0;
    pollfd p{fds[0], POLLIN, 0};
    while (poll(&p, 1, 10'000) > 0 && read(fds[0], &ch, 1) == 1 && ch != '\n') line += ch;
    out_ = fds[0];
    const auto at = line.find("\"listening\":");
    if (at == std::string::npos) throw std::runtime_error("emulator did not start");
    port_ = static_cast<std::uint16_t>(std::stoi(line.substr(at + 12)));
  }
  ~Emulator() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    close(out_);
  }
  std::uint16_t port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::uint16_t port_ = 0;
};

// range(0): pacing period in us (0 = back to back, 1000 = the 1 kHz control rate).
void BM_RoundTripLoopback(benchmark::State& state) {
  Emulator emu;
  // The bridge's own configuration and limits (from the URDF), as the node loads them.
  const auto config = bridge::BridgeConfig::load(TWEEZERS_HW_BRIDGE_CONFIG);
  safety::Supervisor sup(bridge::make_limits(config), config.safety);
  const link::Endpoint at = link::Endpoint::resolve("127.0.0.1", emu.port());
  link::ControllerLink link(sup, link::UdpSocket::bind("127.0.0.1", 0), at);
  const std::uint64_t period = static_cast<std::uint64_t>(state.range(0)) * 1000;
  std::vector<double> rtt_us;
  rtt_us.reserve(1 << 20);
  std::uint64_t lost = 0;
  // Warm up: first state configures the link; probes until then are 10 ms apart.
  for (int i = 0; i < 200 && sup.lifecycle() != safety::Lifecycle::kActive; ++i) {
    const std::uint64_t now = tweezers::common::monotonic_ns();
    link.send(now);
    link.socket().wait_readable(20);
    link.receive(tweezers::common::monotonic_ns());
    sup.tick(tweezers::common::monotonic_ns());
  }
  if (sup.lifecycle() != safety::Lifecycle::kActive) {
    state.SkipWithError("emulator never answered (model hash mismatch?)");
    return;
  }
  std::uint64_t next = tweezers::common::monotonic_ns();
  for (auto _ : state) {
    if (period > 0) {
      next += period;
      tweezers::common::sleep_until_ns(next);
    }
    const std::uint64_t before = link.counters().states;
    link.send(tweezers::common::monotonic_ns());
    if (!link.socket().wait_readable(100)) {
      ++lost;
      continue;
    }
    link.receive(tweezers::common::monotonic_ns());
    if (link.counters().states > before) {
      rtt_us.push_back(static_cast<double>(link.last_rtt_ns()) / 1e3);
    }
  }
  const auto s = tweezers::common::summarize(rtt_us);
  state.counters["p50_us"] = s.p50;
  state.counters["p99_us"] = s.p99;
  state.counters["max_us"] = s.max;
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_RoundTripLoopback)
    ->Arg(0)
    ->Arg(1000)
    ->UseRealTime()
    ->MinTime(5.0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
