// The control path allocates nothing after start-up (DESIGN.md 7, as Drake's LimitMalloc
// tests do): supervisor submit/tick, link receive/send and the emulator's serve loop,
// over a real loopback socket, with every allocation of the binary counted
// (tests/support/alloc_counter.hpp).
#include <gtest/gtest.h>

#include "common/clock.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/emulator/emulator_config.hpp"
#include "hw/emulator/server.hpp"
#include "hw/link/controller_link.hpp"
#include "tests/hw/child_process.hpp"
#include "tests/support/alloc_counter.hpp"

namespace tweezers::hw::testing {
namespace {

TEST(NoAlloc, ControlPathAllocatesNothing) {
  const std::string src = env_or_throw("TWEEZERS_SOURCE_DIR");
  auto emu_config = emulator::EmulatorConfig::load(src + "/config/services/hw_emulator.yaml");
  emulator::Server server(emulator::make_plant(emu_config), link::UdpSocket::bind("127.0.0.1", 0),
                          {.drop_fraction = 0.1, .delay_ns = 0, .silent_after = 0, .seed = 3});
  const auto config = bridge::BridgeConfig::load(src + "/config/services/hw_bridge.yaml");
  safety::Supervisor sup(bridge::make_limits(config), config.safety);
  link::ControllerLink link(sup, link::UdpSocket::bind("127.0.0.1", 0),
                            link::Endpoint::resolve("127.0.0.1", server.socket().local_port()));
  safety::CommandInput cmd;
  cmd.count = static_cast<std::uint32_t>(sup.limits().joints.size());
  cmd.model_hash = sup.limits().model_hash;
  cmd.mode = 1;
  cmd.qdot_d[1] = 0.5;
  // Simulated time, 1 ms per period, so the test does not depend on the machine's speed.
  std::uint64_t t = common::monotonic_ns();
  const auto period = [&] {
    t += 1'000'000;
    link.receive(t);
    ++cmd.seq;
    cmd.stamp_ns = t;
    sup.submit(cmd, t);
    link.send(t);
    server.serve_once(-1, 200'000);
  };
  for (int i = 0; i < 50; ++i) period();  // warm-up: first state, activation
  ASSERT_EQ(sup.lifecycle(), safety::Lifecycle::kActive);
  const tweezers::test::AllocationCounter counter;
  for (int i = 0; i < 3000; ++i) period();
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(link.counters().states, 2000U);  // the loop really ran the flow
  EXPECT_GT(server.counters().dropped, 100U);
}

}  // namespace
}  // namespace tweezers::hw::testing
