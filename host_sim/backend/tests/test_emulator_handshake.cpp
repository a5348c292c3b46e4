#include <catch2/catch.hpp>
#include <string>

#include "emulator_rig.hpp"
#include "hexlog.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;

namespace {
std::vector<Bytes> packets_in(const Bytes& raw) {
  pioneer::PacketReader reader;
  std::vector<Bytes> out;
  std::span<const std::uint8_t> input{raw.data(), raw.size()};
  while (!input.empty()) {
    input = input.subspan(reader.feed(input, 0));
    for (auto e = reader.next(); e != pioneer::ReadEvent::none; e = reader.next()) {
      if (e == pioneer::ReadEvent::packet) out.emplace_back(reader.packet().begin(), reader.packet().end());
    }
  }
  return out;
}

std::vector<std::uint8_t> types(const std::vector<Bytes>& packets) {
  std::vector<std::uint8_t> t;
  for (const Bytes& p : packets) t.push_back(p.empty() ? 0xFF : p[0]);
  return t;
}

hal::Micros to_micros(double seconds) { return static_cast<hal::Micros>(seconds * 1e6 + 0.5); }
}  // namespace

TEST_CASE("emulator: replays the recorded ARIA session and answers as AMRISim did", "[emulator][recording]") {
  const std::vector<HexRecord> log = read_hexlog(recorded_session_path());
  REQUIRE(log.size() > 20);
  EmulatorRig rig;
  rig.keep_alive = false;  // the recording's own pulses keep the link
  const double t0 = log.front().time_s;

  // 1. The handshake: SYNC0 and SYNC1 echoes byte-identical to AMRISim's; SYNC2 names us.
  for (std::size_t i = 0; i < 6; i += 2) {
    REQUIRE(log[i].from_client);
    REQUIRE_FALSE(log[i + 1].from_client);
    rig.send_raw(log[i].bytes);
    rig.service_now();
    const Bytes reply = rig.link.client.drain_written();
    if (i < 4) {
      CHECK(reply == log[i + 1].bytes);
    } else {
      const std::vector<Bytes> p = packets_in(reply);
      REQUIRE(p.size() == 1);
      pioneer::Identity id;
      REQUIRE(pioneer::decode_sync2_reply(p[0], id));
      CHECK(id.name == "fastnav-robot-sim");
      CHECK(id.robot_class == "Pioneer");
      CHECK(id.subclass == "p2dx");
      pioneer::Identity recorded;
      const std::vector<Bytes> recorded_packets = packets_in(log[i + 1].bytes);
      REQUIRE(pioneer::decode_sync2_reply(recorded_packets.at(0), recorded));
      CHECK(recorded.robot_class == id.robot_class);
    }
  }
  CHECK(rig.emulator.state() == LinkState::ready);

  // 2. The rest of the client's bytes at their recorded times; the robot's packets in order.
  std::vector<Bytes> ours, theirs;
  std::size_t sips_before_close_ours = 0, sips_before_close_theirs = 0;
  bool closed = false;
  for (std::size_t i = 6; i < log.size(); ++i) {
    const hal::Micros t = to_micros(log[i].time_s - t0);
    if (!log[i].from_client) {
      for (const Bytes& p : packets_in(log[i].bytes)) {
        theirs.push_back(p);
        if (!closed && pioneer::is_standard_sip(p[0])) ++sips_before_close_theirs;
      }
      continue;
    }
    rig.run_until(t);
    rig.send_raw(log[i].bytes);
    rig.service_now();
    const std::vector<Bytes> got = rig.received();
    for (const Bytes& p : got) {
      if (!closed && pioneer::is_standard_sip(p[0])) ++sips_before_close_ours;
    }
    ours.insert(ours.end(), got.begin(), got.end());
    if (log[i].bytes.size() > 3 && log[i].bytes[3] == static_cast<std::uint8_t>(pioneer::Command::close)) closed = true;
  }
  rig.run_for_ms(1000);
  const std::vector<Bytes> after_close = rig.received();

  // OPEN then CONFIG: a SIP first, then the CONFIG reply, as in the recording.
  REQUIRE(ours.size() >= 2);
  REQUIRE(theirs.size() >= 2);
  CHECK(types(ours)[0] == pioneer::kSipStopped);
  CHECK(types(ours)[1] == pioneer::kConfigReply);
  CHECK(types(theirs)[0] == types(ours)[0]);
  CHECK(types(theirs)[1] == types(ours)[1]);
  pioneer::ConfigReply config;
  REQUIRE(pioneer::decode_config_reply(ours[1], config) == pioneer::ConfigError::ok);
  CHECK(config.robot_type == "Pioneer");
  CHECK(config.subtype == "p2dx");
  CHECK(config.sip_cycle == 100);
  CHECK(config.watchdog == 2000);
  CHECK(config.name == "fastnav-robot-sim");
  CHECK(config.trans_veltop == 2200);
  CHECK(config.rot_veltop == 500);
  // The recorded settings took effect: SETV 3000 (capped), SETA +-300, SETRV 150, SETRA +-100.
  CHECK(rig.model.max_speed_mps() == Approx(2.2F));
  CHECK(rig.model.trans_accel_mps2() == Approx(0.3F));
  CHECK(rig.model.trans_decel_mps2() == Approx(0.3F));
  CHECK(rig.model.max_turn_rate_radps() == Approx(core::deg_to_rad(150.0F)));
  CHECK(rig.model.rot_decel_radps2() == Approx(core::deg_to_rad(100.0F)));
  // Only SIPs besides the CONFIG reply, one every 100 ms like AMRISim's (within one).
  for (std::size_t i = 2; i < ours.size(); ++i) CHECK(pioneer::is_standard_sip(ours[i][0]));
  CHECK(sips_before_close_ours + 1 >= sips_before_close_theirs);
  CHECK(sips_before_close_ours <= sips_before_close_theirs + 1);
  // CLOSE: SIPs stop, the robot waits for a new SYNC0.
  CHECK(after_close.empty());
  CHECK(rig.emulator.state() == LinkState::wait_sync0);
  CHECK(rig.emulator.counters().unknown_commands == 0);
  CHECK(rig.emulator.counters().bad_checksums == 0);
}

TEST_CASE("emulator: the recorded SIP's tail layout is the one it sends", "[emulator][recording]") {
  const std::vector<HexRecord> log = read_hexlog(recorded_session_path());
  pioneer::Sip recorded;
  bool found = false;
  for (const HexRecord& r : log) {
    if (r.from_client) continue;
    for (const Bytes& p : packets_in(r.bytes)) {
      if (!found && pioneer::decode_sip(p, recorded) == pioneer::SipError::ok) found = true;
    }
  }
  REQUIRE(found);
  EmulatorRig rig;
  rig.open_session();
  rig.run_for_ms(100);
  const std::vector<pioneer::Sip> sips = EmulatorRig::sips(rig.received());
  REQUIRE_FALSE(sips.empty());
  const pioneer::Sip& ours = sips.back();
  CHECK(ours.tail_fields == recorded.tail_fields);
  CHECK(ours.tail.digin == recorded.tail.digin);
  CHECK(ours.tail.digout == recorded.tail.digout);
  CHECK(ours.tail_extra_size == recorded.tail_extra_size);
  for (std::size_t i = 0; i < recorded.tail_extra_size; ++i) CHECK(ours.tail_extra[i] == recorded.tail_extra[i]);
  CHECK(ours.battery == 125);
  CHECK(ours.tail.battery_x10 == 125);
  CHECK((ours.flags & pioneer::Sip::kMotorsEnabled) != 0);
  CHECK((ours.flags & 0x02U) != 0);  // the front sonar array is on
}

TEST_CASE("emulator: WMS2 junk before SYNC0 (ARIA on a serial line) is skipped", "[emulator]") {
  EmulatorRig rig;
  rig.send_bytes({'W', 'M', 'S', '2', '\r'});
  rig.send(pioneer::encode_command(std::uint8_t{0}));
  rig.service_now();
  CHECK(rig.link.client.drain_written() == Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  CHECK(rig.emulator.state() == LinkState::wait_sync1);
  CHECK(rig.emulator.counters().junk_bytes >= 5);
}

TEST_CASE("emulator: a SYNC out of sequence restarts the handshake - SYNC0 restarts it anywhere", "[emulator]") {
  EmulatorRig rig;
  rig.send(pioneer::encode_command(std::uint8_t{0}));
  rig.send(pioneer::encode_command(std::uint8_t{2}));  // SYNC2 where SYNC1 belongs
  rig.service_now();
  CHECK(rig.emulator.state() == LinkState::wait_sync0);
  CHECK(rig.received().size() == 1);  // only the SYNC0 echo
  rig.send(pioneer::encode_command(std::uint8_t{0}));
  rig.send(pioneer::encode_command(std::uint8_t{1}));
  rig.send(pioneer::encode_command(std::uint8_t{0}));  // a client that timed out starts over
  rig.send(pioneer::encode_command(std::uint8_t{1}));
  rig.send(pioneer::encode_command(std::uint8_t{2}));
  rig.service_now();
  CHECK(rig.emulator.state() == LinkState::ready);
  const std::vector<Bytes> replies = rig.received();
  REQUIRE(replies.size() == 5);
  CHECK(replies[4][0] == pioneer::kSync2Reply);
  CHECK(rig.emulator.counters().handshakes == 1);
}

TEST_CASE("emulator: OPEN with and without its argument starts the SIPs", "[emulator]") {
  for (const bool with_argument : {true, false}) {
    INFO("OPEN with argument: " << with_argument);
    EmulatorRig rig;
    for (std::uint8_t sync = 0; sync < 3; ++sync) rig.send(pioneer::encode_command(sync));
    rig.service_now();
    rig.received();
    rig.run_for_ms(500);
    CHECK(rig.received().empty());  // no SIPs before OPEN
    rig.send(with_argument ? pioneer::encode_command(pioneer::Command::open, 1) : pioneer::encode_command(pioneer::Command::open));
    rig.service_now();
    CHECK(rig.emulator.state() == LinkState::open);
    rig.run_for_ms(1000);
    const std::vector<pioneer::Sip> sips = EmulatorRig::sips(rig.received());
    CHECK(sips.size() == 11);  // one at OPEN, then every 100 ms
  }
}
