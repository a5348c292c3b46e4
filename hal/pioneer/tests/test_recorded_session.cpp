// Conformance with a real capture: ARIA's client talking to AMRISim over TCP
// (shared/pioneer/aria-client-amrisim-robot.hexlog). Every packet must frame, decode and
// re-encode to the bytes that were on the wire.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/sip.hpp"
#include "hexlog.hpp"
#include "reader_drain.hpp"

using namespace fastnav::pioneer;
using namespace fastnav::pioneer::test;

namespace {

// Counted in the recording by hand: SYNC0-2, OPEN, CONFIG, BATTERYINFO, ENABLE, SETV, SETA ×2,
// SETRV, SETRA ×2, PULSE ×6, ENABLE 0, CLOSE; and the robot's 3 handshake replies, 1 CONFIG
// reply and 33 SIPs.
constexpr std::size_t kClientPackets = 21;
constexpr std::size_t kRobotPackets = 37;
constexpr std::size_t kRobotSips = 33;

const Session& session() {
  static const Session s = load_hexlog(kRecordedSession);
  return s;
}

Drained read_stream(const Bytes& bytes) {
  PacketReader reader;
  Drained d = read_all(reader, bytes, 4096, 0, false);
  CHECK(reader.stats().packets == d.packets.size());
  CHECK(reader.stats().bad_checksums == 0);
  CHECK(reader.stats().bad_lengths == 0);
  CHECK(reader.stats().junk_bytes == 0);
  CHECK_FALSE(reader.partial());
  return d;
}

// The first packet of that type; the robot's first SIP came in the same TCP segment as, and
// before, the CONFIG reply.
const Bytes& first_of_type(const Drained& d, std::uint8_t type) {
  for (const auto& p : d.packets) {
    if (p[0] == type) return p;
  }
  FAIL("no packet of type " << int{type});
  return d.packets.front();
}

Bytes concat_frames(const std::vector<Frame>& frames) {
  Bytes out;
  for (const Frame& f : frames) out.insert(out.end(), f.view().begin(), f.view().end());
  return out;
}

// AMRISim's CONFIG values, as its packet in the recording carries them.
ConfigReply amrisim_config() {
  ConfigReply c;
  c.robot_type = "Pioneer";
  c.subtype = "p2de";
  c.serial = "SIM";
  c.four_mots = 0;
  c.rot_veltop = c.trans_veltop = c.rot_accel_top = c.trans_accel_top = 9999;
  c.pwm_max = 400;
  c.name = "AMRISim";
  c.sip_cycle = 100;
  c.host_baud = c.aux_baud = 0;
  c.gripper = 0;
  c.front_sonar = 1;
  c.rear_sonar = 1;
  c.low_battery = c.rev_count = 0;
  c.watchdog = 2000;
  c.normal_mpacs = 0;
  c.stall_val = c.stall_count = c.joy_vel = c.joy_rot_vel = 0;
  c.rot_vel_max = 150;
  c.trans_vel_max = 3000;
  c.rot_accel = c.rot_decel = 100;
  c.rot_kp = c.rot_kv = c.rot_ki = 0;
  c.trans_accel = c.trans_decel = 300;
  c.trans_kp = c.trans_kv = c.trans_ki = 0;
  c.front_bumps = c.rear_bumps = c.charger = c.sonar_cycle = 0;
  c.reset_baud = 2;
  c.gyro_type = 0;
  c.drift_factor = 0;
  c.aux2_baud = c.aux3_baud = 0;
  c.ticks_mm = c.shutdown_voltage = 0;
  c.firmware_version = "S.0";
  c.gyro_cw = c.gyro_ccw = 0;
  c.kinematics_delay = 0;
  c.lat_vel_top = c.lat_accel_top = 9999;
  c.lat_vel_max = c.lat_accel = c.lat_decel = 0;
  c.powerbot_charge_threshold = 0;
  return c;
}

}  // namespace

TEST_CASE("the recorded session parses into both directions", "[pioneer][recorded]") {
  const Session& s = session();
  REQUIRE(s.error == "");
  CHECK(s.records.size() == 49);
  CHECK(s.client_to_robot.size() == 162);
  CHECK(s.robot_to_client.size() == 3100);
}

TEST_CASE("every client packet frames with a good checksum and no junk", "[pioneer][recorded]") {
  const Drained d = read_stream(session().client_to_robot);
  CHECK(d.packets.size() == kClientPackets);
  for (const ReadEvent e : d.events) CHECK(e == ReadEvent::packet);
}

TEST_CASE("every robot packet frames with a good checksum and no junk", "[pioneer][recorded]") {
  const Drained d = read_stream(session().robot_to_client);
  CHECK(d.packets.size() == kRobotPackets);
  for (const ReadEvent e : d.events) CHECK(e == ReadEvent::packet);
}

TEST_CASE("every client packet re-encodes from its parsed command to the recorded bytes", "[pioneer][recorded]") {
  const Drained d = read_stream(session().client_to_robot);
  std::vector<Frame> frames;
  for (const auto& payload : d.packets) {
    const CommandPacket c = parse_command(payload);
    INFO("command " << int{c.command});
    switch (c.argument) {
      case CommandPacket::Argument::none: frames.push_back(encode_command(c.command)); break;
      case CommandPacket::Argument::integer: frames.push_back(encode_command(c.command, c.value)); break;
      case CommandPacket::Argument::string: frames.push_back(encode_command(c.command, c.text)); break;
      case CommandPacket::Argument::malformed: FAIL("malformed command"); break;
    }
  }
  CHECK(concat_frames(frames) == session().client_to_robot);
}

TEST_CASE("ARIA's commands in the recording carry the expected arguments", "[pioneer][recorded]") {
  const Drained d = read_stream(session().client_to_robot);
  REQUIRE(d.packets.size() == kClientPackets);
  const auto arg = [&](std::size_t i) { return parse_command(d.packets[i]); };
  CHECK(arg(3).command == static_cast<std::uint8_t>(Command::open));
  CHECK(arg(3).value == 1);  // ARIA sends OPEN with an argument 1
  CHECK(arg(4).command == static_cast<std::uint8_t>(Command::config));
  CHECK(arg(6).command == static_cast<std::uint8_t>(Command::enable));
  CHECK(arg(7).command == static_cast<std::uint8_t>(Command::setv));
  CHECK(arg(7).value == 3000);
  CHECK(arg(9).command == static_cast<std::uint8_t>(Command::seta));
  CHECK(arg(9).value == -300);  // 0x1B: a negative integer (the deceleration)
  CHECK(arg(12).value == -100);
  CHECK(arg(20).command == static_cast<std::uint8_t>(Command::close));
  CHECK(arg(20).argument == CommandPacket::Argument::integer);
  CHECK(arg(20).value == 1);
}

TEST_CASE("the SYNC2 reply is AMRISim / Pioneer / p2de and re-encodes exactly", "[pioneer][recorded]") {
  const Drained d = read_stream(session().robot_to_client);
  REQUIRE(d.packets.size() == kRobotPackets);
  CHECK(d.packets[0] == Bytes{0x00});  // SYNC0 and SYNC1 are echoed
  CHECK(d.packets[1] == Bytes{0x01});
  Identity id;
  REQUIRE(decode_sync2_reply(d.packets[2], id));
  CHECK(id.name == "AMRISim");
  CHECK(id.robot_class == "Pioneer");
  CHECK(id.subclass == "p2de");
  CHECK(to_vector(encode_sync2_reply(id).payload()) == d.packets[2]);
}

TEST_CASE("every SIP decodes and re-encodes exactly", "[pioneer][recorded][sip]") {
  const Drained d = read_stream(session().robot_to_client);
  std::size_t sips = 0;
  for (const auto& payload : d.packets) {
    if (!is_standard_sip(payload[0])) continue;
    ++sips;
    Sip sip;
    REQUIRE(decode_sip(payload, sip) == SipError::ok);
    CHECK(to_vector(encode_sip(sip).payload()) == payload);
  }
  CHECK(sips == kRobotSips);
}

TEST_CASE("the first SIP's fixed part, 16 sonar pairs and tail", "[pioneer][recorded][sip]") {
  const Drained d = read_stream(session().robot_to_client);
  Sip sip;
  REQUIRE(decode_sip(first_of_type(d, kSipStopped), sip) == SipError::ok);
  CHECK_FALSE(sip.moving);
  CHECK(sip.xpos == 0);
  CHECK(sip.ypos == 0);
  CHECK(sip.thpos == 0);
  CHECK(sip.left_vel == 0);
  CHECK(sip.right_vel == 0);
  CHECK(sip.battery == 130);  // 13.0 V
  CHECK(sip.stall_bumpers == 0);
  CHECK(sip.flags == 0x1F);  // motors enabled, sonar arrays 1-4
  CHECK((sip.flags & Sip::kMotorsEnabled) != 0);
  CHECK(sip.compass == 0);
  REQUIRE(sip.sonar_count == 16);
  for (std::uint8_t i = 0; i < 16; ++i) {
    CHECK(sip.sonars[i].number == i);
    CHECK(sip.sonars[i].range == 0x48E1);  // 18657 units: AMRISim's "no echo"
  }
  CHECK(sip.tail_fields == 9);
  CHECK(sip.tail.grip_state == 0);
  CHECK(sip.tail.anport == 0);
  CHECK(sip.tail.analog == 0);
  CHECK(sip.tail.digin == 0xFF);
  CHECK(sip.tail.digout == 0xFF);
  CHECK(sip.tail.battery_x10 == 130);
  CHECK(sip.tail.charge_state == 0);
  CHECK(sip.tail.rot_vel == 0);
  CHECK(sip.tail.fault_flags == 0);
  REQUIRE(sip.tail_extra_size == 4);  // fields after FAULTFLAGS, kept raw
  CHECK(sip.tail_extra[2] == 0x81);
}

TEST_CASE("the last SIP shows the motors disabled after ENABLE 0", "[pioneer][recorded][sip]") {
  const Drained d = read_stream(session().robot_to_client);
  Sip sip;
  REQUIRE(decode_sip(d.packets.back(), sip) == SipError::ok);
  CHECK(sip.flags == 0x1E);
  CHECK((sip.flags & Sip::kMotorsEnabled) == 0);
}

TEST_CASE("AMRISim's CONFIG reply decodes to its values", "[pioneer][recorded][config]") {
  const Drained d = read_stream(session().robot_to_client);
  const auto& payload = first_of_type(d, kConfigReply);
  ConfigReply c;
  REQUIRE(decode_config_reply(payload, c) == ConfigError::ok);
  CHECK(c == amrisim_config());
  CHECK(c.subtype == "p2de");
  CHECK(c.name == "AMRISim");
  CHECK(c.firmware_version == "S.0");
  CHECK(c.watchdog == 2000);
  CHECK(c.trans_vel_max == 3000);
  CHECK(c.reset_baud == 2);
}

TEST_CASE("encoding AMRISim's CONFIG values reproduces the recorded packet byte for byte",
          "[pioneer][recorded][config]") {
  const Drained d = read_stream(session().robot_to_client);
  const Frame f = encode_config_reply(amrisim_config());
  REQUIRE_FALSE(f.empty());
  CHECK(to_vector(f.payload()) == first_of_type(d, kConfigReply));
  // ...and so the whole frame, checksum included (0x7F5F in the recording).
  CHECK(f.size == 3 + 0x79);
  CHECK(f.bytes[f.size - 2] == 0x7F);
  CHECK(f.bytes[f.size - 1] == 0x5F);
}
