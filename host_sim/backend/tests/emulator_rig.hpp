#pragma once
// An emulator on the built-in room, driven over an in-memory stream by a test playing the
// client: the model and the emulator advance together in 10 ms ticks of emulator time.
#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/sip.hpp"
#include "memory_stream.hpp"

namespace fastnav::host_sim::test {

using Bytes = std::vector<std::uint8_t>;

struct EmulatorRig {
  World world = World::room(8.0F, 6.0F, 0.1F);
  PioneerModel model{world, core::Pose2{world.centre_m(), 0.0F}, model_params_for(pioneer::pioneer_2dx().robot)};
  StreamPair link;
  RobotEmulator emulator{model, link.robot};
  hal::Micros now = 0;
  pioneer::PacketReader client_reader;

  /// While open, the rig sends a PULSE every 500 ms as ARIA does, so long runs do not trip
  /// the firmware watchdog; the watchdog tests turn this off.
  bool keep_alive = true;
  hal::Micros last_pulse = 0;

  /// Advances emulator time to `t_us` in ticks, servicing each tick.
  void run_until(hal::Micros t_us, hal::Micros tick = 10 * hal::kMicrosPerMilli) {
    while (now < t_us) {
      now = std::min(now + tick, t_us);
      if (keep_alive && emulator.state() == LinkState::open && now - last_pulse >= 500 * hal::kMicrosPerMilli) {
        send(pioneer::encode_command(pioneer::Command::pulse));
        last_pulse = now;
      }
      model.advance_to(now);
      emulator.service(now);
    }
  }
  void run_for_ms(hal::Micros ms) { run_until(now + ms * hal::kMicrosPerMilli); }
  /// Client writes; the emulator reads it at its next service (call service_now to force).
  void send(const pioneer::Frame& f) { send_raw(f.view()); }
  void send_bytes(std::initializer_list<std::uint8_t> bytes) { send_raw(Bytes(bytes)); }
  void send_raw(std::span<const std::uint8_t> bytes) { link.client.write(bytes, 0); }
  void service_now() { emulator.service(now); }
  /// Every packet the robot sent since the last call (payloads, type byte first).
  std::vector<Bytes> received() {
    std::vector<Bytes> out;
    const Bytes raw = link.client.drain_written();
    std::span<const std::uint8_t> input{raw.data(), raw.size()};
    while (!input.empty()) {
      input = input.subspan(client_reader.feed(input, now));
      for (auto e = client_reader.next(); e != pioneer::ReadEvent::none; e = client_reader.next()) {
        if (e == pioneer::ReadEvent::packet) out.emplace_back(client_reader.packet().begin(), client_reader.packet().end());
      }
    }
    return out;
  }
  /// The SIPs among `packets`, decoded.
  static std::vector<pioneer::Sip> sips(const std::vector<Bytes>& packets) {
    std::vector<pioneer::Sip> out;
    for (const Bytes& p : packets) {
      pioneer::Sip s;
      if (pioneer::decode_sip(p, s) == pioneer::SipError::ok) out.push_back(s);
    }
    return out;
  }
  /// SYNC0..2, OPEN 1, ENABLE 1: a session ready to drive; clears what the robot sent.
  void open_session() {
    for (std::uint8_t sync = 0; sync < 3; ++sync) {
      send(pioneer::encode_command(sync));
      service_now();
    }
    send(pioneer::encode_command(pioneer::Command::open, 1));
    send(pioneer::encode_command(pioneer::Command::enable, 1));
    service_now();
    received();
  }
};

}  // namespace fastnav::host_sim::test
