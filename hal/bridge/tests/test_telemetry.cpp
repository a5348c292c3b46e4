// The telemetry record: its three frames byte by byte, round trips and saturation, records
// broken by a missing frame, the SIP watcher on relayed bytes, and the publisher on a bus.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>
#include <vector>

#include "fastnav/bridge/loopback_can.hpp"
#include "fastnav/bridge/telemetry.hpp"
#include "fastnav/bridge/telemetry_publisher.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace {

using namespace fastnav;
using bridge::Telemetry;

class SteadyClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};
const SteadyClock kClock;

Telemetry sample() {
  Telemetry t;
  t.sequence = 42;
  t.x_m = 1.234F;
  t.y_m = -5.678F;
  t.heading_rad = 1.5F;
  t.v_mps = 0.3F;
  t.w_radps = -0.25F;
  t.flags = bridge::kMotorsEnabled | bridge::kLinkUp;
  t.battery_v = 12.9F;
  t.sip_age_us = 80000;
  t.state = bridge::NavigatorState::follow;
  t.has_goal = true;
  t.goal_x_m = 7.5F;
  t.goal_y_m = 2.25F;
  return t;
}

}  // namespace

TEST_CASE("telemetry: the three frames byte by byte") {
  const bridge::TelemetryFrames f = bridge::encode_telemetry(sample(), 0x6F0);
  CHECK(f[0].id == 0x6F0);
  CHECK(f[1].id == 0x6F1);
  CHECK(f[2].id == 0x6F2);
  for (const auto& fr : f) CHECK(fr.length == 8);
  // x 1234 mm = 0x0004D2, y -5678 mm = 0xFFE9D2 (int24), heading 1.5 rad * 32768 / pi = 15646 = 0x3D1E
  CHECK(f[0].data == std::array<std::uint8_t, 8>{0xD2, 0x04, 0x00, 0xD2, 0xE9, 0xFF, 0x1E, 0x3D});
  // v 300 mm/s = 0x012C, w -250 mrad/s = 0xFF06, flags 0x21, battery 129, sequence 42, age 8
  CHECK(f[1].data == std::array<std::uint8_t, 8>{0x2C, 0x01, 0x06, 0xFF, 0x21, 129, 42, 8});
  // state 2 (follow), sequence 42, goal 7500 mm = 0x001D4C, 2250 mm = 0x0008CA
  CHECK(f[2].data == std::array<std::uint8_t, 8>{2, 42, 0x4C, 0x1D, 0x00, 0xCA, 0x08, 0x00});
}

TEST_CASE("telemetry: a record round-trips to the unit of each field, values saturate, no goal is said") {
  bridge::TelemetryDecoder d(0x6F0);
  Telemetry out;
  const bridge::TelemetryFrames f = bridge::encode_telemetry(sample(), 0x6F0);
  CHECK_FALSE(d.on_frame(f[0], out));
  CHECK_FALSE(d.on_frame(f[1], out));
  REQUIRE(d.on_frame(f[2], out));
  CHECK(out.x_m == Approx(1.234).margin(0.0005));
  CHECK(out.y_m == Approx(-5.678).margin(0.0005));
  CHECK(out.heading_rad == Approx(1.5).margin(1e-4));
  CHECK(out.v_mps == Approx(0.3).margin(0.0005));
  CHECK(out.w_radps == Approx(-0.25).margin(0.0005));
  CHECK(out.flags == (bridge::kMotorsEnabled | bridge::kLinkUp));
  CHECK(out.battery_v == Approx(12.9).margin(0.05));
  CHECK(out.sip_age_us == 80000);
  CHECK(out.sequence == 42);
  CHECK(out.state == bridge::NavigatorState::follow);
  CHECK(out.has_goal);
  CHECK(out.goal_x_m == Approx(7.5).margin(0.0005));

  Telemetry big;
  big.x_m = 1e6F;
  big.v_mps = -100.0F;
  big.battery_v = 300.0F;
  const bridge::TelemetryFrames g = bridge::encode_telemetry(big, 0x6F0);
  for (const auto& fr : g) (void)d.on_frame(fr, out);
  CHECK(out.x_m == Approx(8388.607).margin(0.001));
  CHECK(out.v_mps == Approx(-32.768).margin(0.001));
  CHECK(out.battery_v == Approx(25.5).margin(0.01));
  CHECK_FALSE(out.has_goal);
  CHECK(out.state == bridge::NavigatorState::unknown);
  CHECK(out.sip_age_us == -1);
  CHECK(d.stats().records == 2);
}

TEST_CASE("telemetry: a missing or reordered frame breaks only its record, other ids are ignored") {
  bridge::TelemetryDecoder d(0x6F0);
  Telemetry out;
  const bridge::TelemetryFrames a = bridge::encode_telemetry(sample(), 0x6F0);
  Telemetry s2 = sample();
  s2.sequence = 43;
  const bridge::TelemetryFrames b = bridge::encode_telemetry(s2, 0x6F0);
  CHECK_FALSE(d.on_frame(a[0], out));
  CHECK_FALSE(d.on_frame(a[2], out));  // motion missing
  CHECK(d.stats().broken == 1);
  CHECK_FALSE(d.on_frame(b[0], out));
  CHECK_FALSE(d.on_frame(b[1], out));
  hal::CanFrame foreign = b[2];
  foreign.id = 0x123;
  CHECK_FALSE(d.on_frame(foreign, out));
  REQUIRE(d.on_frame(b[2], out));
  CHECK(out.sequence == 43);
  hal::CanFrame stale = a[2];  // a state frame whose sequence does not match
  CHECK_FALSE(d.on_frame(b[0], out));
  CHECK_FALSE(d.on_frame(b[1], out));
  CHECK_FALSE(d.on_frame(stale, out));
  CHECK(d.stats().broken == 2);
  CHECK(d.stats().records == 1);
}

TEST_CASE("telemetry: the SIP watcher finds the pose in relayed bytes, cut anywhere, among commands") {
  pioneer::Sip sip;
  sip.xpos = 1000;  // 840 mm
  sip.ypos = 500;   // 420 mm
  sip.thpos = 1024; // a quarter turn
  sip.left_vel = 200;
  sip.right_vel = 200;
  sip.flags = 0x0001;  // motors on
  sip.battery = 125;
  const pioneer::Frame f = pioneer::encode_sip(sip);
  const pioneer::Frame pulse = pioneer::encode_command(pioneer::Command::pulse);
  std::vector<std::uint8_t> bytes(pulse.view().begin(), pulse.view().end());
  bytes.insert(bytes.end(), f.view().begin(), f.view().end());
  // The robot's SYNC2 reply first: the watcher takes the p2dx's factors from it.
  const pioneer::Frame hello = pioneer::encode_sync2_reply({"robot", "Pioneer", "p2dx"});
  bytes.insert(bytes.begin(), hello.view().begin(), hello.view().end());
  bridge::SipWatcher w;
  for (std::size_t i = 0; i < bytes.size(); i += 5) {
    w.feed(std::span<const std::uint8_t>(bytes.data() + i, std::min<std::size_t>(5, bytes.size() - i)), 1000);
  }
  REQUIRE(w.sips() == 1);
  const Telemetry t = bridge::telemetry_from_state(w.state(), 1000 + 50000);
  CHECK(t.x_m == Approx(0.84).margin(0.002));
  CHECK(t.y_m == Approx(0.42).margin(0.002));
  CHECK(t.heading_rad == Approx(3.14159 / 2).margin(0.01));
  CHECK(t.v_mps == Approx(0.2).margin(0.001));
  CHECK((t.flags & bridge::kMotorsEnabled) != 0);
  CHECK((t.flags & bridge::kLinkUp) != 0);
  CHECK(t.sip_age_us == 50000);
}

TEST_CASE("telemetry: the publisher sends a record about every period, with the newest pose") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto reader = net->attach(4096);
  bridge::TelemetryOutput out;
  out.bus = net->attach(64);
  bridge::TelemetryPublisher pub(std::move(out), kClock, 50 * hal::kMicrosPerMilli);
  pioneer::Sip sip;
  sip.xpos = 2000;
  const pioneer::Frame hello = pioneer::encode_sync2_reply({"robot", "Pioneer", "p2dx"});
  pub.feed(hello.view(), false);
  const pioneer::Frame f = pioneer::encode_sip(sip);
  pub.feed(f.view(), false);
  pub.set_navigator(bridge::NavigatorState::replan, true, 3.0F, 4.0F);
  pub.start();
  bridge::TelemetryDecoder d;
  Telemetry t;
  int records = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (records < 5 && std::chrono::steady_clock::now() < end) {
    hal::CanFrame fr;
    if (reader->receive(fr, 100 * hal::kMicrosPerMilli).ok() && d.on_frame(fr, t)) ++records;
  }
  pub.stop();
  CHECK(records == 5);
  CHECK(t.x_m == Approx(1.68).margin(0.002));
  CHECK(t.state == bridge::NavigatorState::replan);
  CHECK(t.goal_y_m == Approx(4.0));
  CHECK(pub.records() >= 5);
  CHECK(pub.sips() == 1);
}

TEST_CASE("telemetry: as a producer's sink (period 0) it sends each published record once, the last one at close") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto reader = net->attach(4096);
  bridge::TelemetryOutput out;
  out.bus = net->attach(64);
  out.producer_only = true;
  bridge::TelemetryPublisher pub(std::move(out), kClock, 0);
  pub.start();
  hal::TelemetrySink& sink = pub;
  bridge::TelemetryDecoder d;
  Telemetry t;
  hal::CanFrame fr;
  // Nothing before the first record: no SIP-based records for a producer.
  CHECK(reader->receive(fr, 150 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
  hal::TelemetryRecord r;
  r.pose = core::Pose2{{1.5F, -0.25F}, 0.5F};
  r.robot.stamp_us = kClock.now_us();
  r.robot.left_wheel_mps = r.robot.right_wheel_mps = 0.3F;
  r.robot.motors_enabled = true;
  r.robot.odometry = core::Pose2{{9.0F, 9.0F}, 0.0F};  // the producer's pose wins over odometry
  r.has_goal = true;
  r.goal = {4.0F, 2.0F};
  const hal::NavigatorState states[] = {hal::NavigatorState::plan, hal::NavigatorState::follow, hal::NavigatorState::replan,
                                        hal::NavigatorState::arrived};
  std::vector<Telemetry> got;
  for (std::size_t i = 0; i < 3; ++i) {
    r.state = states[i];
    sink.publish(r);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (got.size() <= i && std::chrono::steady_clock::now() < end)
      if (reader->receive(fr, 100 * hal::kMicrosPerMilli).ok() && d.on_frame(fr, t)) got.push_back(t);
  }
  r.state = states[3];
  sink.publish(r);
  sink.close();  // the pending record still goes out
  while (reader->receive(fr, 100 * hal::kMicrosPerMilli).ok())
    if (d.on_frame(fr, t)) got.push_back(t);
  REQUIRE(got.size() == 4);  // once each: no repeats between publishes
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].state == states[i]);
    CHECK(got[i].sequence == i);
  }
  CHECK(got[0].x_m == Approx(1.5).margin(0.001));
  CHECK(got[0].y_m == Approx(-0.25).margin(0.001));
  CHECK(got[0].heading_rad == Approx(0.5).margin(0.001));
  CHECK(got[0].v_mps == Approx(0.3).margin(0.001));
  CHECK((got[0].flags & bridge::kMotorsEnabled) != 0);
  CHECK(got[0].has_goal);
  CHECK(got[0].goal_x_m == Approx(4.0).margin(0.001));
  CHECK(got[0].goal_y_m == Approx(2.0).margin(0.001));
  CHECK(sink.records() == 4);
  CHECK(sink.errors() == 0);
}
