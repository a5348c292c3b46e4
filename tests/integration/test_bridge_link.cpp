// The Pioneer client reaching the robot emulator through the host bridge, on the host: the
// emulator on real TCP loopback, a relay (TCP <-> ISO-TP over the in-process CAN bus, the
// stand-in for vcan here), and PioneerBase over a CanByteStream on the same bus, as
// `fastnav probe --robot can:...` does. The same session runs on real vcan in the VM.
// Wall clock: generous bounds.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "emulator_server.hpp"
#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/bridge/loopback_can.hpp"
#include "fastnav/bridge/relay.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/tcp_stream.hpp"

namespace {

using namespace fastnav;
using hal::BaseStatus;
using hal::kMicrosPerMilli;
using hal::kMicrosPerSecond;

const posix::MonotonicClock kClock;

bridge::CanStreamOptions ids(std::uint32_t tx, std::uint32_t rx) {
  bridge::CanStreamOptions o;
  o.tx_id = tx;
  o.rx_id = rx;
  o.isotp.block_size = 16;
  return o;
}

template <class P>
bool eventually(double seconds, P&& pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

}  // namespace

TEST_CASE("bridge link: PioneerBase drives the emulator through TCP <-> CAN (ISO-TP) <-> the client") {
  auto server = test::EmulatorServer::tcp();
  auto net = bridge::LoopbackCanNetwork::create();
  auto gateway_node = net->attach(4096);
  auto controller_node = net->attach(4096);

  bridge::RelayEndpoint robot;
  robot.name = "tcp:127.0.0.1:" + std::to_string(server->port());
  robot.reopen = true;
  robot.open = [port = server->port()](hal::Micros timeout) {
    return bridge::plain_stream(posix::connect_tcp("127.0.0.1", port, timeout));
  };
  bridge::RelayEndpoint can;
  can.name = "can:loopback:0x601:0x600";
  bridge::CanByteStream* gateway_stream = nullptr;
  can.open = [&](hal::Micros) {
    auto s = std::make_unique<bridge::CanByteStream>(*gateway_node, kClock, ids(0x601, 0x600));
    gateway_stream = s.get();
    return bridge::StreamResult::success({std::move(s), {}});
  };
  bridge::Relay relay(std::move(robot), std::move(can));
  REQUIRE(relay.start(2 * kMicrosPerSecond));

  pioneer::LinkOpener opener = [&] {
    return pioneer::LinkOpener::result_type::success(
        std::make_unique<bridge::CanByteStream>(*controller_node, kClock, ids(0x600, 0x601)));
  };
  pioneer::PioneerBase base(std::move(opener), kClock);
  REQUIRE(base.connect(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(std::string(base.identity().subclass.data()) == "p2dx");

  hal::RobotState state{};
  int fresh = 0;
  const auto watch = [&](double seconds, auto&& command) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      command();
      if (base.poll(state, 200 * kMicrosPerMilli) == BaseStatus::ok) ++fresh;
    }
  };
  watch(1.0, [] {});
  CHECK(fresh >= 6);  // SIPs at 10 Hz through the tunnel
  CHECK(fresh <= 12);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  watch(2.0, [&] { (void)base.set_velocity(0.3F, 0.0F); });
  CHECK(server->truth().v_mps == Approx(0.3F).margin(0.01));
  CHECK(state.odometry.position.x() > 0.2F);
  REQUIRE(base.stop() == BaseStatus::ok);
  CHECK(eventually(3.0, [&] { return server->truth().v_mps == 0.0F; }));
  base.disconnect();
  CHECK(eventually(2.0, [&] { return !server->truth().motors_enabled; }));

  const bridge::RelayCounters c = relay.counters();
  CHECK(c.a_to_b.bytes > 1000);  // SIPs
  CHECK(c.b_to_a.bytes > 50);    // commands
  CHECK(c.a_to_b.drops == 0);
  CHECK(c.b_to_a.drops == 0);
  REQUIRE(gateway_stream != nullptr);
  const bridge::CanStreamStats g = gateway_stream->stats();
  CHECK(g.rx.dropped() == 0);
  CHECK(g.tx.messages > 20);
  CHECK(base.health().faults == 0);
  relay.stop();
}

TEST_CASE("bridge link: the bridge restarts, the client reports the fault and reconnects through it") {
  auto server = test::EmulatorServer::tcp();
  auto net = bridge::LoopbackCanNetwork::create();
  auto gateway_node = net->attach(4096), controller_node = net->attach(4096);
  int opens = 0;
  bridge::RelayEndpoint robot;
  robot.name = "tcp:robot";
  robot.reopen = true;
  robot.open = [&, port = server->port()](hal::Micros timeout) {
    auto s = posix::connect_tcp("127.0.0.1", port, timeout);
    if (s) ++opens;
    return bridge::plain_stream(std::move(s));
  };
  bridge::RelayEndpoint can;
  can.name = "can";
  can.open = [&](hal::Micros) {
    auto s = std::make_unique<bridge::CanByteStream>(*gateway_node, kClock, ids(0x601, 0x600));
    return bridge::StreamResult::success({std::move(s), {}});
  };
  bridge::RelayOptions ro;
  ro.reopen_interval_us = 200 * kMicrosPerMilli;
  bridge::Relay relay(std::move(robot), std::move(can), ro);
  REQUIRE(relay.start(2 * kMicrosPerSecond));
  pioneer::BaseConfig config;
  config.reconnect_interval_us = 200 * kMicrosPerMilli;
  pioneer::PioneerBase base(
      [&] {
        return pioneer::LinkOpener::result_type::success(
            std::make_unique<bridge::CanByteStream>(*controller_node, kClock, ids(0x600, 0x601)));
      },
      kClock, config);
  REQUIRE(base.connect(10 * kMicrosPerSecond) == BaseStatus::ok);
  hal::RobotState state{};
  REQUIRE(eventually(3.0, [&] { return base.poll(state, 100 * kMicrosPerMilli) == BaseStatus::ok; }));
  // The bridge goes away (both its endpoints close) and comes back, as a restarted gateway:
  // the client sees the link fail, and its reconnects find the robot again.
  relay.stop();
  CHECK(eventually(4.0, [&] { return base.poll(state, 50 * kMicrosPerMilli) == BaseStatus::link_fault; }));
  REQUIRE(relay.start(2 * kMicrosPerSecond));
  CHECK(eventually(15.0, [&] { return base.poll(state, 100 * kMicrosPerMilli) == BaseStatus::ok; }));
  CHECK(base.health().reconnects >= 1);
  CHECK(opens >= 2);
  base.disconnect();
  relay.stop();
}
