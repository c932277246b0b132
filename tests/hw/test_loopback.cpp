// The bridge's core against the emulator process over real UDP on loopback: the flow,
// each safety rule end to end, and malformed datagrams both ways.
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "hw/protocol/codec.hpp"
#include "hw/protocol/crc32c.hpp"
#include "tests/hw/bridge_harness.hpp"

namespace tweezers::hw::testing {
namespace {

using protocol::ControlMode;
using safety::Event;

constexpr std::size_t kWrist = 1;   // wrist_pitch: +-1 rad, 31.4 rad/s
constexpr std::size_t kSlider = 0;  // +-0.2 m, 2 m/s
constexpr std::uint64_t kMs = 1'000'000;

TEST(Loopback, CommandsReachTheEmulatorAndStateComesBack) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  b.run(200, [&](std::uint64_t now) {
    if (b.ticks() % 2 == 0) b.sup().submit(b.velocity(kWrist, 1.0, now), now);
  });
  EXPECT_EQ(b.sup().lifecycle(), safety::Lifecycle::kActive);
  EXPECT_GT(b.link().counters().states, 150U);
  EXPECT_EQ(b.link().counters().rejected_total(), 0U);
  const auto& st = b.link().state();
  EXPECT_EQ(st.count, 11);
  EXPECT_EQ(st.model_hash, b.sup().limits().model_hash);
  EXPECT_EQ(st.mode, ControlMode::kVelocity);
  EXPECT_NEAR(st.qdot[kWrist], 1.0, 1e-9);
  EXPECT_GT(st.q[kWrist], 0.1);  // ~0.2 rad after 0.2 s at 1 rad/s
  EXPECT_LT(st.q[kWrist], 0.3);
  EXPECT_EQ(st.q[kSlider], 0.0);
  EXPECT_GT(b.link().last_rtt_ns(), 0U);
  const std::string final = emu.stop();
  EXPECT_GT(EmulatorProcess::field(final, "commands"), 150);
  EXPECT_EQ(EmulatorProcess::field(final, "wrong_model"), 0);
}

TEST(Loopback, NonFiniteAndOutOfRangeCommandsNeverReachTheWire) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  b.run(100, [&](std::uint64_t now) {
    auto c = b.velocity(kWrist, 1.0, now);
    if (b.ticks() % 3 == 0) c.qdot_d[kWrist] = std::numeric_limits<double>::quiet_NaN();
    if (b.ticks() % 3 == 1) c.qdot_d[kWrist] = std::numeric_limits<double>::infinity();
    if (b.ticks() % 3 == 2) c.qdot_d[kWrist] = 100.0;  // > 2 x 31.4 rad/s
    b.sup().submit(c, now);
  });
  EXPECT_GT(b.sup().counters().get(Event::kRejectedNonFinite), 50U);
  EXPECT_GT(b.sup().counters().get(Event::kRejectedRange), 25U);
  EXPECT_EQ(b.sup().counters().get(Event::kAccepted), 0U);
  EXPECT_EQ(b.link().state().q[kWrist], 0.0);
  const std::string final = emu.stop();
  EXPECT_EQ(EmulatorProcess::field(final, "non_finite"), 0);  // nothing bad was sent
}

TEST(Loopback, VelocityAndPositionHeldToTheUrdfLimits) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  double max_sent = 0.0;
  double max_sent_q = -1.0;
  // 3 m/s asked of the 2 m/s slider, for long enough to run into its 0.2 m limit.
  b.run(400, [&](std::uint64_t now) {
    b.sup().submit(b.velocity(kSlider, 3.0, now), now);
    max_sent = std::max(max_sent, b.link().last_tick().cmd.qdot_d[kSlider]);
    max_sent_q = std::max(max_sent_q, b.link().last_tick().cmd.q_d[kSlider]);
  });
  EXPECT_LE(max_sent, 2.0);
  EXPECT_NEAR(max_sent, 2.0, 1e-9);
  EXPECT_LE(max_sent_q, 0.2);
  EXPECT_GT(b.sup().counters().get(Event::kClampedVelocity), 0U);
  EXPECT_GT(b.sup().counters().get(Event::kClampedAcceleration), 0U);  // 40 m/s^2 ramp
  EXPECT_GT(b.sup().counters().get(Event::kClampedPosition), 0U);
  // At the limit the bridge itself stops asking for motion.
  EXPECT_NEAR(b.link().last_tick().cmd.qdot_d[kSlider], 0.0, 1e-9);
  EXPECT_NEAR(b.link().state().q[kSlider], 0.2, 1e-9);
}

TEST(Loopback, StaleCommandsAreIgnored) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  b.run(100, [&](std::uint64_t now) {
    b.sup().submit(b.velocity(kWrist, 1.0, now - 60 * kMs), now);  // max age 50 ms
  });
  EXPECT_GT(b.sup().counters().get(Event::kIgnoredStale), 80U);
  EXPECT_EQ(b.link().state().q[kWrist], 0.0);
  EXPECT_EQ(b.link().state().mode, ControlMode::kHold);
}

TEST(Loopback, MissedDeadlineHoldsWithinOnePeriod) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  const std::uint64_t deadline = b.config().safety.command_deadline_ns;
  std::uint64_t last_rx = 0;
  std::uint64_t previous = 0;
  std::uint64_t first_hold = 0;
  std::uint64_t before_hold = 0;
  double q_after_hold = 0.0;
  b.run(
      300,
      [&](std::uint64_t now) {
        if (b.ticks() < 100) {
          b.sup().submit(b.velocity(kWrist, 1.0, now), now);
          last_rx = now;
        }
        if (first_hold != 0 && now > first_hold + 30 * kMs && q_after_hold == 0.0) {
          q_after_hold = b.link().state().q[kWrist];
        }
      },
      [&](std::uint64_t now) {
        if (b.ticks() >= 100 && first_hold == 0 &&
            b.link().last_tick().cmd.mode == ControlMode::kHold) {
          first_hold = now;
          before_hold = previous;
        }
        previous = now;
      });
  ASSERT_NE(first_hold, 0U);
  EXPECT_GT(first_hold, last_rx + deadline);   // not before the deadline...
  EXPECT_LE(before_hold, last_rx + deadline);  // ...and the first period after it
  EXPECT_EQ(b.sup().counters().get(Event::kDeadlineHold), 1U);
  EXPECT_EQ(b.link().state().mode, ControlMode::kHold);
  EXPECT_EQ(b.link().state().qdot[kWrist], 0.0);
  EXPECT_GT(q_after_hold, 0.05);
  EXPECT_EQ(b.link().state().q[kWrist], q_after_hold);  // it stays where it stopped
}

TEST(Loopback, FreshCommandsResumeAfterADeadlineHold) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  b.run(150, [&](std::uint64_t now) {
    if (b.ticks() < 20 || b.ticks() >= 80) b.sup().submit(b.velocity(kWrist, 1.0, now), now);
  });
  EXPECT_EQ(b.sup().counters().get(Event::kDeadlineHold), 1U);
  EXPECT_EQ(b.link().state().mode, ControlMode::kVelocity);
  EXPECT_NEAR(b.link().state().qdot[kWrist], 1.0, 1e-9);
}

TEST(Loopback, EstopLatchesUntilRearmed) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  double q_at_estop = 0.0;
  double q_before_rearm = 0.0;
  bool saw_estop_status = false;
  b.run(400, [&](std::uint64_t now) {
    const std::uint64_t t = b.ticks();
    if (t == 100) b.sup().engage_estop();
    if (t == 110) q_at_estop = b.link().state().q[kWrist];
    if (t == 300) {
      q_before_rearm = b.link().state().q[kWrist];
      b.sup().rearm();
    }
    if (t >= 100 && t < 300 && (b.link().state().status & protocol::kStatusEstop) != 0) {
      saw_estop_status = true;
    }
    // The servo keeps commanding throughout, fresh every period.
    b.sup().submit(b.velocity(kWrist, 1.0, now), now);
  });
  EXPECT_TRUE(saw_estop_status);
  EXPECT_GT(q_at_estop, 0.05);
  EXPECT_EQ(q_before_rearm, q_at_estop);  // 190 ms of fresh commands, no motion
  EXPECT_GT(b.sup().counters().get(Event::kIgnoredEstop), 150U);
  EXPECT_GT(b.link().state().q[kWrist], q_before_rearm + 0.05);  // moves again after re-arm
  EXPECT_EQ(b.sup().counters().get(Event::kEstopEngaged), 1U);
  EXPECT_EQ(b.sup().counters().get(Event::kEstopRearmed), 1U);
}

TEST(Loopback, SilentControllerIsAFaultAndIsNotFlooded) {
  EmulatorProcess emu({"--silent-after", "50"});
  BridgeHarness b(emu.port());
  std::uint64_t sent_at_fault = 0;
  b.run(
      1200, [&](std::uint64_t now) { b.sup().submit(b.velocity(kWrist, 1.0, now), now); },
      [&](std::uint64_t) {
        if (sent_at_fault == 0 && b.sup().lifecycle() == safety::Lifecycle::kFault) {
          sent_at_fault = b.link().counters().sent;
        }
      });
  EXPECT_EQ(b.sup().lifecycle(), safety::Lifecycle::kFault);
  EXPECT_EQ(b.sup().counters().get(Event::kControllerSilent), 1U);
  ASSERT_GT(sent_at_fault, 0U);
  // ~1.1 s of silence: 10, 20, 40, ... 500 ms probes, not 1100 datagrams.
  const std::uint64_t probes = b.link().counters().sent - sent_at_fault;
  EXPECT_GE(probes, 4U);
  EXPECT_LE(probes, 10U);
  const std::string final = emu.stop();
  EXPECT_EQ(EmulatorProcess::field(final, "replies"), 50);
}

TEST(Loopback, ControllerThatComesBackIsRecovered) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  bool faulted = false;
  b.run(600, [&](std::uint64_t now) {
    if (b.ticks() == 100) kill(emu.pid(), SIGSTOP);
    if (b.ticks() == 300) kill(emu.pid(), SIGCONT);
    if (b.sup().lifecycle() == safety::Lifecycle::kFault) faulted = true;
    b.sup().submit(b.velocity(kWrist, 0.5, now), now);
  });
  EXPECT_TRUE(faulted);
  EXPECT_EQ(b.sup().counters().get(Event::kControllerSilent), 1U);
  EXPECT_EQ(b.sup().counters().get(Event::kControllerRecovered), 1U);
  EXPECT_EQ(b.sup().lifecycle(), safety::Lifecycle::kActive);
  EXPECT_EQ(b.link().state().mode, ControlMode::kVelocity);
}

TEST(Loopback, DroppedAndDelayedRepliesKeepTheFlow) {
  EmulatorProcess emu({"--drop", "0.3", "--delay-us", "2000", "--seed", "7"});
  BridgeHarness b(emu.port());
  std::uint64_t min_rtt = std::numeric_limits<std::uint64_t>::max();
  b.run(
      300, [&](std::uint64_t now) { b.sup().submit(b.velocity(kWrist, 1.0, now), now); },
      [&](std::uint64_t) {
        if (b.link().counters().states > 0) min_rtt = std::min(min_rtt, b.link().last_rtt_ns());
      });
  EXPECT_EQ(b.sup().counters().get(Event::kControllerSilent), 0U);
  const double ratio = static_cast<double>(b.link().counters().states) /
                       static_cast<double>(b.link().counters().sent);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 0.85);
  // Every reply was held back 2 ms. The link stamps a reply with the tick's `now`, taken
  // just before it reads the socket, so one arriving in between reads up to that gap
  // short; 100 us covers it.
  EXPECT_GE(min_rtt, 2'000'000U - 100'000U);
  const std::string final = emu.stop();
  EXPECT_GT(EmulatorProcess::field(final, "dropped"), 40);
}

// Stands between the bridge and the emulator, forwarding both ways, so a test can slip
// bad datagrams to the bridge from the controller's own address.
class Proxy {
 public:
  explicit Proxy(std::uint16_t emulator_port)
      : front_(link::UdpSocket::bind("127.0.0.1", 0)),
        back_(link::UdpSocket::bind("127.0.0.1", 0)),
        emulator_(link::Endpoint::resolve("127.0.0.1", emulator_port)) {}
  std::uint16_t port() const { return front_.local_port(); }
  void pump() {
    link::Endpoint from;
    long n = 0;
    while ((n = front_.receive(buf_, from)) >= 0) {
      bridge_ = from;
      known_ = true;
      back_.send_to(std::span(buf_).first(static_cast<std::size_t>(n)), emulator_);
    }
    while ((n = back_.receive(buf_, from)) >= 0) {
      if (known_) front_.send_to(std::span(buf_).first(static_cast<std::size_t>(n)), bridge_);
    }
  }
  void inject(std::span<const std::uint8_t> bytes) {
    if (known_) front_.send_to(bytes, bridge_);
  }

 private:
  link::UdpSocket front_;
  link::UdpSocket back_;
  link::Endpoint emulator_;
  link::Endpoint bridge_;
  bool known_ = false;
  std::array<std::uint8_t, 2048> buf_{};
};

std::vector<std::uint8_t> valid_state(std::uint32_t hash, std::uint32_t echo_seq) {
  protocol::StateDatagram s;
  s.count = 11;
  s.model_hash = hash;
  s.echo_seq = echo_seq;
  s.q[kWrist] = 0.9;  // would show in the state if a bad datagram were accepted
  std::vector<std::uint8_t> out(protocol::kMaxDatagramSize);
  out.resize(protocol::encode(s, out));
  return out;
}

void fix_crc(std::vector<std::uint8_t>& d) {
  const std::uint32_t crc = protocol::crc32c(std::span(d).first(d.size() - 4));
  for (std::size_t i = 0; i < 4; ++i)
    d[d.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

TEST(Loopback, MalformedStatesAreRejectedAndCountedWithoutDisturbingTheFlow) {
  EmulatorProcess emu;
  Proxy proxy(emu.port());
  BridgeHarness b(proxy.port());
  const std::uint32_t hash = b.sup().limits().model_hash;
  int injected = 0;
  bool bad_seen = false;
  b.run(
      300, [&](std::uint64_t now) { b.sup().submit(b.velocity(kWrist, 0.2, now), now); },
      [&](std::uint64_t) {
        if (b.link().state().q[kWrist] > 0.5) bad_seen = true;
      },
      [&] {
        proxy.pump();
        if (b.ticks() < 50 || b.ticks() % 10 != 0) return;
        // Far-future echo_seq so that only the decoder can be what rejects them.
        auto d = valid_state(hash, 0x7FFFFFF0U);
        switch ((b.ticks() / 10) % 6) {
          case 0:
            d.resize(d.size() / 2);
            break;  // truncated
          case 1:
            d[100] ^= 0x10;
            break;  // bad CRC
          case 2:
            d[2] = 9;
            fix_crc(d);
            break;  // wrong version
          case 3:
            d.push_back(0);
            break;  // wrong length
          case 4:
            for (auto& x : d) x = static_cast<std::uint8_t>(x * 31 + 7);
            break;  // garbage
          case 5:
            d[30] = 0xFF;
            d[0] = 0;
            break;  // bad magic
        }
        proxy.inject(d);
        ++injected;
      });
  const auto& c = b.link().counters();
  const auto count = [&](protocol::DecodeError e) {
    return c.rejected[static_cast<std::size_t>(e)];
  };
  EXPECT_GE(injected, 20);
  EXPECT_GT(count(protocol::DecodeError::kTruncated), 0U);
  EXPECT_GT(count(protocol::DecodeError::kBadCrc), 0U);
  EXPECT_GT(count(protocol::DecodeError::kBadVersion), 0U);
  EXPECT_GT(count(protocol::DecodeError::kBadLength), 0U);
  EXPECT_GT(count(protocol::DecodeError::kBadMagic), 0U);
  EXPECT_EQ(c.rejected_total(), static_cast<std::uint64_t>(injected));
  EXPECT_FALSE(bad_seen);
  EXPECT_EQ(b.sup().counters().get(Event::kControllerSilent), 0U);
  EXPECT_GT(c.states, 250U);
  EXPECT_EQ(b.sup().lifecycle(), safety::Lifecycle::kActive);
}

TEST(Loopback, ForeignAndMalformedCommandsToTheEmulatorAreCounted) {
  EmulatorProcess emu;
  BridgeHarness b(emu.port());
  link::UdpSocket intruder = link::UdpSocket::bind("127.0.0.1", 0);
  const link::Endpoint emu_at = link::Endpoint::resolve("127.0.0.1", emu.port());
  const link::Endpoint bridge_at = link::Endpoint::resolve("127.0.0.1", b.local_port());
  std::array<std::uint8_t, 64> junk{};
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<std::uint8_t>(i * 37 + 1);
  b.run(200, [&](std::uint64_t now) {
    b.sup().submit(b.velocity(kWrist, 0.2, now), now);
    if (b.ticks() % 10 == 5) {
      intruder.send_to(junk, emu_at);
      intruder.send_to(std::span(junk).first(10), emu_at);
      intruder.send_to(junk, bridge_at);  // not from the controller's address
    }
  });
  EXPECT_GT(b.link().counters().foreign, 15U);
  EXPECT_EQ(b.link().counters().rejected_total(), 0U);
  EXPECT_GT(b.link().counters().states, 150U);
  const std::string final = emu.stop();
  EXPECT_GE(EmulatorProcess::field(final, "truncated"), 19);
  EXPECT_GE(EmulatorProcess::field(final, "bad_magic"), 19);
}

}  // namespace
}  // namespace tweezers::hw::testing
