#pragma once
// The robot side of the Pioneer protocol (ARCOS as a robot of the family runs it) over any
// hal::ByteStream, on a PioneerModel: the SYNC0/1/2 handshake, OPEN/CLOSE, the motion and
// setting commands, CONFIG, a SIP every 100 ms while open, and the firmware watchdog (2 s
// without a client packet: the robot stops, and moves again when packets return; the link
// stays open). Non-blocking and stepped: the caller advances the model and calls service().
// Nothing here allocates after construction.
#include <array>
#include <cstdint>
#include <string>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::host_sim {

struct EmulatorOptions {
  std::string name = "fastnav-robot-sim";  ///< SYNC2 reply and CONFIG name
  /// The model emulated: SYNC2's class and subclass, the units of every SIP and command, the
  /// bumpers and sonar arrays CONFIG reports. The PioneerModel must be built for its body.
  pioneer::RobotParams robot = pioneer::pioneer_2dx();
  hal::Micros sip_period_us = 100 * hal::kMicrosPerMilli;
  hal::Micros watchdog_us = 2000 * hal::kMicrosPerMilli;  ///< firmware watchdog
  hal::Micros write_timeout_us = 20 * hal::kMicrosPerMilli;  ///< per packet sent
};

/// Where the emulator is in the connection's life.
enum class LinkState : std::uint8_t {
  wait_sync0,  ///< idle: only SYNC0 is answered
  wait_sync1,
  wait_sync2,
  ready,       ///< handshake done, waiting for OPEN
  open,        ///< SIPs flowing, commands accepted
};
const char* to_string(LinkState s) noexcept;

/// Counters for tests and logs.
struct EmulatorCounters {
  std::uint32_t packets = 0;           ///< good packets handled (any state)
  std::uint32_t bad_checksums = 0;
  std::uint32_t bad_lengths = 0;
  std::uint32_t abandoned = 0;          ///< partial packets timed out
  std::uint64_t junk_bytes = 0;         ///< bytes skipped before a header
  std::uint32_t unknown_commands = 0;   ///< commands this robot does not implement (ignored)
  std::uint32_t malformed_commands = 0; ///< known commands with a bad argument (ignored)
  std::uint32_t ignored_before_open = 0;  ///< packets that made no sense in the handshake
  std::uint32_t handshakes = 0;         ///< SYNC2 replies sent
  std::uint32_t opens = 0;
  std::uint32_t closes = 0;
  std::uint32_t sips_sent = 0;
  std::uint32_t watchdog_trips = 0;
  std::uint32_t write_failures = 0;     ///< packets that could not be written in full
};

class RobotEmulator {
 public:
  /// `model` and `stream` must outlive the emulator.
  RobotEmulator(PioneerModel& model, hal::ByteStream& stream, EmulatorOptions options = {});

  /// One service pass at emulator time `now_us` (non-decreasing): reads what is available
  /// (time-out 0), handles every complete packet, runs the firmware watchdog, and sends the
  /// SIPs that are due while open. Returns the stream's state: closed once the peer is gone
  /// (the caller then reset()s for the next client). O(bytes read + packets); allocates nothing.
  hal::IoStatus service(hal::Micros now_us) noexcept;

  /// Back to waiting for SYNC0 (a new client): SIPs stop, the robot stops, the reader forgets
  /// partial input. O(1).
  void reset() noexcept;

  LinkState state() const noexcept { return state_; }
  bool watchdog_tripped() const noexcept { return watchdog_tripped_; }
  const EmulatorCounters& counters() const noexcept { return counters_; }
  const EmulatorOptions& options() const noexcept { return options_; }
  /// When the next SIP is due (meaningful while open). O(1).
  hal::Micros next_sip_us() const noexcept { return next_sip_us_; }

 private:
  void handle_packet(std::span<const std::uint8_t> payload, hal::Micros now_us) noexcept;
  void handle_handshake(std::uint8_t command, bool bare, hal::Micros now_us) noexcept;
  void handle_command(std::span<const std::uint8_t> payload, hal::Micros now_us) noexcept;
  void open_link(hal::Micros now_us) noexcept;
  void close_link() noexcept;
  void send(const pioneer::Frame& frame) noexcept;
  void send_sip() noexcept;
  void send_config() noexcept;
  void run_watchdog(hal::Micros now_us) noexcept;

  PioneerModel* model_;
  hal::ByteStream* stream_;
  EmulatorOptions options_;
  pioneer::PacketReader reader_{};
  LinkState state_ = LinkState::wait_sync0;
  hal::Micros next_sip_us_ = 0;
  hal::Micros last_packet_us_ = 0;
  bool watchdog_tripped_ = false;
  bool closed_ = false;
  EmulatorCounters counters_{};
  std::array<std::uint8_t, 512> read_buffer_{};
};

}  // namespace fastnav::host_sim
