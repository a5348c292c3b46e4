#pragma once
// The client side of one Pioneer connection, as a protocol state machine over bytes: the
// SYNC0/1/2 handshake with retries, OPEN, the commands, keep-alive PULSE, the controller-side
// command watchdog and silent-robot detection. It does its own I/O on a hal::ByteStream but
// keeps no thread and no heap: the handshake runs in steps that wait no longer than asked
// (begin_open/advance_open), so a bare-metal loop can run it between its other work;
// TickedPioneerBase builds the robot base on it, tests run it directly.
#include <cstdint>
#include <string_view>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/pioneer/odometry.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/robot_params.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::pioneer {

struct SessionConfig {
  /// The robot's parameters as the user gives them (a named model or a parameter file);
  /// null: chosen from the robot table by the SYNC2 reply's class and subclass, and a robot
  /// the table does not know is refused rather than taken for another model.
  const RobotParams* params = nullptr;
  /// An ARIA parameter file's text (param_file.hpp), applied over the entry chosen: the
  /// model above, else the table's entry of the Subclass the file names, else the robot's
  /// own; a robot none of them knows starts from neutral values that the file must complete.
  /// The text must outlive the session; empty: none.
  std::string_view params_file{};
  /// After OPEN the session asks for CONFIG and waits this long for the reply (robots with
  /// older firmware send none: the model's limits then stand alone).
  hal::Micros config_timeout_us = 1000 * hal::kMicrosPerMilli;
  hal::Micros sync_step_timeout_us = 1000 * hal::kMicrosPerMilli;  ///< ARIA: 1 s per step
  int handshake_attempts = 5;                                      ///< ARIA gives up after 5
  /// PULSE after this long without other traffic; well inside the robot's 2 s watchdog.
  hal::Micros pulse_interval_us = 500 * hal::kMicrosPerMilli;
  /// The controller-side watchdog: with no set_velocity/stop for this long, the session
  /// commands a stop itself (a crashed or stuck planner must not leave the robot driving).
  hal::Micros command_timeout_us = 500 * hal::kMicrosPerMilli;
  /// A robot that sends no SIP for this long is reported as a link fault.
  hal::Micros sip_timeout_us = 1000 * hal::kMicrosPerMilli;
  /// On a serial line, ARIA writes this radio-modem string before SYNC0; robots skip it.
  bool send_modem_preamble = false;
  bool sonar_on = true;
  hal::Micros write_timeout_us = 200 * hal::kMicrosPerMilli;
};

struct SessionStats {
  std::uint32_t sips = 0;
  std::uint32_t bad_sips = 0;
  std::uint32_t other_packets = 0;
  std::uint32_t pulses_sent = 0;
  std::uint32_t watchdog_stops = 0;  ///< stops the command watchdog sent
  std::uint32_t handshake_restarts = 0;
  std::uint32_t configs = 0;         ///< CONFIG replies decoded
  std::uint32_t bad_configs = 0;     ///< CONFIG replies that did not decode
};

/// Where a handshake begun by begin_open() stands after advance_open().
struct OpenProgress {
  bool pending = true;                          ///< still under way: call advance_open() again
  hal::BaseStatus status = hal::BaseStatus::ok;  ///< once finished: what open() returns
};

/// What service() saw.
enum class ServiceEvent : std::uint8_t {
  idle,       ///< nothing new
  new_state,  ///< at least one SIP arrived
  fault,      ///< the link broke or the robot went silent; the session is closed
};

class PioneerSession {
 public:
  PioneerSession(hal::ByteStream& link, const hal::Clock& clock, const SessionConfig& config = {}) noexcept;

  /// The handshake, the robot's parameters (see SessionConfig::params), OPEN and CONFIG, then
  /// waits for the first SIP and the CONFIG reply: at most `timeout_us` in all (and at most
  /// handshake_attempts × 3 sync steps). ok, timeout (silent robot), handshake_failed (it
  /// answered wrongly every time), refused (a robot the table does not know: fault_reason()
  /// says which; nothing was sent after SYNC2), io_error (the transport failed).
  /// Blocks on the stream up to `timeout_us`: begin_open() then advance_open() until done.
  hal::BaseStatus open(hal::Micros timeout_us) noexcept;
  /// Starts the handshake open() does, without waiting: forgets the robot's state and
  /// identity, sets the deadline `timeout_us` from now. Sends nothing yet. O(1).
  void begin_open(hal::Micros timeout_us) noexcept;
  /// Runs the handshake begun by begin_open(): reads what arrives within `wait_us` (0 polls
  /// once), answers it, sends the next SYNC/OPEN/CONFIG, restarts an attempt whose step timed
  /// out. Returns pending until it finishes with open()'s status; a finished handshake stays
  /// finished (pending false, the same status) until begin_open(). O(bytes read + 1) plus the
  /// sends, each bounded by SessionConfig::write_timeout_us; allocates nothing.
  OpenProgress advance_open(hal::Micros wait_us) noexcept;
  /// Carries the odometry of an earlier session with the same robot into this one (after a
  /// reconnect): the robot's counters went on while the link was down, so the pose stays
  /// continuous instead of restarting within half the counter range. Its CONFIG reply comes
  /// along too, so open() does not wait for CONFIG again. Call before open(). O(kMaxPayload).
  void continue_from(const PioneerSession& earlier) noexcept;
  bool is_open() const noexcept { return open_; }

  /// Reads what arrives within `wait_us` (until the first SIP when one comes), decodes it,
  /// then runs the timers: keep-alive PULSE, the command watchdog, the silent-robot check.
  /// O(bytes read); allocates nothing.
  ServiceEvent service(hal::Micros wait_us) noexcept;

  // The commands: not_connected unless open; each is O(1) plus its writes, each bounded by
  // SessionConfig::write_timeout_us; none allocates.
  /// ENABLE: one write.
  hal::BaseStatus enable_motors(bool on) noexcept;
  /// VEL in mm/s and RVEL in deg/s, clamped to the robot's limits; restarts the command
  /// watchdog. Two writes.
  hal::BaseStatus set_velocity(float v_mps, float w_radps) noexcept;
  /// STOP: one write.
  hal::BaseStatus stop() noexcept;
  /// E-STOP and motors off: two writes.
  hal::BaseStatus emergency_stop() noexcept;
  /// STOP, motors off, CLOSE; the session is closed afterwards whatever the link says. Three
  /// writes at most.
  void close() noexcept;

  const hal::RobotState& state() const noexcept { return state_; }
  /// The parameters every packet is decoded and encoded with (valid after the handshake).
  const RobotParams& params() const noexcept { return params_; }
  /// The robot's CONFIG reply, decoded; false if it sent none. The views point into the
  /// session's own copy of the packet. O(packet); allocates nothing.
  bool config(ConfigReply& out) const noexcept;
  /// The CONFIG reply's payload as it arrived (empty if none). O(1).
  std::span<const std::uint8_t> config_packet() const noexcept { return {config_payload_.data(), config_size_}; }
  /// The model's body, ring and limits, its speeds bounded by CONFIG's TransVelMax and
  /// RotVelMax and its accelerations taken from CONFIG when the robot sent them. O(1).
  const core::RobotDescription& description() const noexcept { return description_; }
  const hal::RobotIdentity& identity() const noexcept { return identity_; }
  const SessionStats& stats() const noexcept { return stats_; }
  const ReaderStats& reader_stats() const noexcept { return reader_.stats(); }
  /// Why the last fault happened (a static string).
  const char* fault_reason() const noexcept { return fault_reason_; }

 private:
  enum class Reply : std::uint8_t { none, packet, io_error };
  /// The handshake's stages: SYNC0..2 (with attempts), then OPEN/SONAR/CONFIG sent and the
  /// first SIP awaited, then the CONFIG reply awaited.
  enum class OpenStage : std::uint8_t { idle, sync, first_sip, config_reply, finished };
  OpenProgress finish_open(hal::BaseStatus status) noexcept;
  /// One pass of the SYNC stage: true when it moved on (a reply handled, an attempt restarted)
  /// and should be run again at once; false when it needs bytes.
  bool sync_step(hal::Micros now, OpenProgress& done) noexcept;
  hal::BaseStatus start_attempt() noexcept;
  hal::BaseStatus send_open_commands() noexcept;
  hal::BaseStatus send(const Frame& frame) noexcept;
  Reply pump(hal::Micros wait_us) noexcept;
  void handle_packet(std::span<const std::uint8_t> payload) noexcept;
  bool choose_params() noexcept;
  void update_description() noexcept;
  void fault(const char* reason) noexcept;

  hal::ByteStream& link_;
  const hal::Clock& clock_;
  SessionConfig config_;
  PacketReader reader_;
  RobotParams params_{};
  SipInterpreter interpreter_;
  std::array<std::uint8_t, kMaxPayload> config_payload_{};
  std::size_t config_size_ = 0;  ///< 0: no CONFIG reply yet
  core::RobotDescription description_{};
  hal::RobotState state_{};
  hal::RobotIdentity identity_{};
  SessionStats stats_{};
  bool open_ = false;
  bool continue_odometry_ = false;
  bool new_state_ = false;
  bool motion_commanded_ = false;  ///< a non-zero velocity is in force on the robot
  hal::Micros last_tx_us_ = 0;
  hal::Micros last_command_us_ = 0;
  hal::Micros last_sip_us_ = 0;
  // The handshake in progress (begin_open/advance_open).
  OpenStage stage_ = OpenStage::idle;
  hal::BaseStatus open_status_ = hal::BaseStatus::not_connected;
  hal::Micros open_deadline_us_ = 0;
  hal::Micros step_until_us_ = 0;    ///< the SYNC step's reply is due by then
  hal::Micros config_until_us_ = 0;  ///< the CONFIG reply is waited for until then
  int attempt_ = 0;
  bool attempt_started_ = false;
  bool answered_wrongly_ = false;
  bool sent_close_ = false;
  std::uint8_t sync_step_ = 0;
  std::uint8_t sent_step_ = 0xFF;  ///< the SYNC step sent last (0xFF: none this attempt)
  const char* fault_reason_ = "";
  std::array<char, 160> refusal_{};  ///< why the robot was refused (names what it sent)
};

}  // namespace fastnav::pioneer
