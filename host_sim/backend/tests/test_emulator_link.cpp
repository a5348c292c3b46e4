#include <catch2/catch.hpp>

#include "emulator_rig.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;
using pioneer::Command;
using pioneer::encode_command;

TEST_CASE("emulator: firmware watchdog stops the robot after 2 s of silence - link stays open", "[emulator][watchdog]") {
  EmulatorRig rig;
  rig.keep_alive = false;
  rig.open_session();
  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(1990);
  CHECK(rig.emulator.counters().watchdog_trips == 0);
  CHECK(rig.model.velocity_setpoint_mps() == Approx(0.3F));
  rig.run_for_ms(20);  // 2 s since the VEL
  CHECK(rig.emulator.counters().watchdog_trips == 1);
  CHECK(rig.emulator.watchdog_tripped());
  CHECK(rig.model.velocity_setpoint_mps() == 0.0F);
  rig.run_for_ms(1500);
  CHECK_FALSE(rig.model.moving());
  CHECK(rig.emulator.state() == LinkState::open);
  CHECK(EmulatorRig::sips(rig.received()).size() >= 30);  // SIPs never stopped
  CHECK(rig.emulator.counters().watchdog_trips == 1);

  // Packets return: motion is accepted again.
  rig.send(encode_command(Command::vel, 200));
  rig.run_for_ms(1000);
  CHECK_FALSE(rig.emulator.watchdog_tripped());
  CHECK(rig.model.velocity_mps() == Approx(0.2F));
}

TEST_CASE("emulator: pulses every 500 ms (as ARIA sends them) keep the watchdog quiet", "[emulator][watchdog]") {
  EmulatorRig rig;
  rig.keep_alive = false;
  rig.open_session();
  rig.send(encode_command(Command::vel, 300));
  for (int i = 0; i < 12; ++i) {
    rig.run_for_ms(500);
    rig.send(encode_command(Command::pulse));
  }
  CHECK(rig.emulator.counters().watchdog_trips == 0);
  CHECK(rig.model.velocity_mps() == Approx(0.3F));
}

TEST_CASE("emulator: junk and bad checksums are skipped and the link goes on", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send_bytes({0x00, 0x13, 0xFA, 0x42, 0xFB});
  pioneer::Frame corrupt = encode_command(Command::vel, 900);
  corrupt.bytes[corrupt.size - 1] ^= 0x5A;  // a flipped checksum bit pattern
  rig.send(corrupt);
  rig.send_bytes({'g', 'a', 'r', 'b', 'a', 'g', 'e'});
  rig.send(encode_command(Command::vel, 250));
  rig.run_for_ms(2000);
  CHECK(rig.emulator.counters().bad_checksums == 1);
  CHECK(rig.emulator.counters().junk_bytes >= 7);
  CHECK(rig.model.velocity_mps() == Approx(0.25F));  // the good VEL, not the corrupt one
  CHECK(rig.emulator.state() == LinkState::open);
  CHECK(EmulatorRig::sips(rig.received()).size() >= 19);
}

TEST_CASE("emulator: a packet cut in half is abandoned after 100 ms of silence", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  const pioneer::Frame vel = encode_command(Command::vel, 300);
  rig.send_raw(std::span<const std::uint8_t>(vel.bytes.data(), 4));
  rig.run_for_ms(300);
  rig.send(encode_command(Command::vel, 150));
  rig.run_for_ms(1500);
  CHECK(rig.emulator.counters().abandoned == 1);
  CHECK(rig.model.velocity_mps() == Approx(0.15F));
}

TEST_CASE("emulator: SYNC0 while open is a PULSE: no echo - still open", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(std::uint8_t{0}));
  rig.service_now();
  CHECK(rig.received().empty());
  CHECK(rig.emulator.state() == LinkState::open);
}

TEST_CASE("emulator: CLOSE stops the SIPs and the robot - a new handshake opens again", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(1500);
  REQUIRE(rig.model.moving());
  rig.send(encode_command(Command::close, 1));
  rig.service_now();
  CHECK(rig.emulator.state() == LinkState::wait_sync0);
  rig.received();
  rig.run_for_ms(2000);
  CHECK(rig.received().empty());
  CHECK_FALSE(rig.model.moving());
  CHECK(rig.emulator.counters().closes == 1);

  // ARIA's reconnect: SYNC0, SYNC1, SYNC2, OPEN.
  rig.open_session();
  CHECK(rig.emulator.state() == LinkState::open);
  CHECK(rig.emulator.counters().handshakes == 2);
  rig.send(encode_command(Command::vel, 200));
  rig.run_for_ms(1500);
  CHECK(rig.model.velocity_mps() == Approx(0.2F));
}

TEST_CASE("emulator: a client already open is answered with SIPs - so it can CLOSE and start over", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  // A new client (the old one vanished) begins with SYNC0: a pulse while open; it sees SIPs.
  rig.send(encode_command(std::uint8_t{0}));
  rig.run_for_ms(200);
  const std::vector<Bytes> answer = rig.received();
  REQUIRE_FALSE(answer.empty());
  CHECK(pioneer::is_standard_sip(answer.front()[0]));
  rig.send(encode_command(Command::close, 1));
  rig.service_now();
  rig.open_session();
  CHECK(rig.emulator.state() == LinkState::open);
}

TEST_CASE("emulator: a hung-up stream reports closed - reset() waits for the next client", "[emulator]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(1500);
  rig.link.client.hang_up();
  CHECK(rig.emulator.service(rig.now) == hal::IoStatus::closed);
  rig.emulator.reset();
  CHECK(rig.emulator.state() == LinkState::wait_sync0);
  CHECK(rig.model.velocity_setpoint_mps() == 0.0F);
}
