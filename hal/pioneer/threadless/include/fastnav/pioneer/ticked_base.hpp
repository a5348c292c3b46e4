#pragma once
// hal::RobotBase over the Pioneer protocol for a loop with no thread, no heap and no OS: the
// caller's main loop calls tick() (or poll(), which ticks) every cycle, and the base runs the
// handshake with its retries and time-outs, the keep-alive PULSE, the command watchdog, the
// silent-robot and broken-link checks and the reconnect, each tick bounded by the wait it is
// given. A PioneerSession does the protocol; this class owns the link's life around it.
// PioneerBase (host) runs this same base from its service thread.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/pioneer/session.hpp"
#include "fastnav/pioneer/stream_source.hpp"

namespace fastnav::pioneer {

/// How the base keeps the link up. The session's own timers (PULSE, command watchdog, SIP
/// time-out, SYNC step time-out, attempts) are in `session`.
struct LinkTiming {
  SessionConfig session{};
  /// After a link fault, and between failed reconnect attempts.
  hal::Micros reconnect_interval_us = 500 * hal::kMicrosPerMilli;
  hal::Micros reconnect_timeout_us = 5 * hal::kMicrosPerSecond;  ///< per reconnect attempt
  /// connect(): the pause between attempts while the link cannot be opened or does not answer.
  hal::Micros connect_retry_interval_us = 250 * hal::kMicrosPerMilli;
};

enum class LinkPhase : std::uint8_t {
  disconnected,  ///< not connected yet, connect() gave up, or disconnect()
  connecting,    ///< connect() under way: handshaking, or waiting to try again
  open,          ///< states arrive, commands go out
  reconnecting,  ///< after a link fault: waiting, then handshaking again (commands: link_fault)
  refused,       ///< the robot is of a model the base has no parameters for (connect() again)
};

constexpr const char* to_string(LinkPhase p) noexcept {
  switch (p) {
    case LinkPhase::disconnected: return "disconnected";
    case LinkPhase::connecting: return "connecting";
    case LinkPhase::open: return "open";
    case LinkPhase::reconnecting: return "reconnecting";
    case LinkPhase::refused: return "refused";
  }
  return "?";
}

struct LinkHealth {
  std::uint32_t faults = 0;      ///< link faults seen (each starts a reconnect)
  std::uint32_t reconnects = 0;  ///< successful reconnects
  const char* last_error = "";   ///< the newest fault or open failure (valid until the next tick)
  SessionStats session{};        ///< the newest session's counters
  ReaderStats reader{};
};

class TickedPioneerBase final : public hal::RobotBase {
 public:
  /// Over one stream that is never reopened: a reconnect is a new handshake on it.
  TickedPioneerBase(hal::ByteStream& link, const hal::Clock& clock, const LinkTiming& timing = {}) noexcept;
  /// Over streams `source` opens (and reopens after a fault). `source` must outlive the base.
  TickedPioneerBase(StreamSource& source, const hal::Clock& clock, const LinkTiming& timing = {}) noexcept;
  ~TickedPioneerBase() override;
  TickedPioneerBase(const TickedPioneerBase&) = delete;
  TickedPioneerBase& operator=(const TickedPioneerBase&) = delete;

  /// Starts connecting without waiting: attempts (acquire a stream, handshake) follow in
  /// tick() until one opens, the robot is refused, or `timeout_us` passes (phase() says which;
  /// connect_status() what connect() would return). Forgets an earlier session. O(1).
  void begin_connect(hal::Micros timeout_us) noexcept;
  /// One step of the link, waiting at most `wait_us` on the stream (0 polls): the handshake's
  /// next step, or the open session's reading, keep-alive, command watchdog and fault checks,
  /// or a reconnect attempt when one is due. O(bytes read + 1), plus a StreamSource::acquire()
  /// when an attempt starts and writes bounded by SessionConfig::write_timeout_us each;
  /// allocates nothing. With no stream to wait on (between attempts of a source that has
  /// none) it returns at once.
  void tick(hal::Micros wait_us) noexcept;

  LinkPhase phase() const noexcept { return phase_; }
  /// What the last connect attempt came to: ok once open; refused, timeout, handshake_failed
  /// or io_error once connect gave up; timeout while connecting. O(1).
  hal::BaseStatus connect_status() const noexcept { return connect_status_; }
  /// The newest state (its sequence rises across reconnects). O(1).
  const hal::RobotState& latest_state() const noexcept { return state_; }

  /// begin_connect() then tick() until the phase leaves connecting: at most `timeout_us`
  /// (plus one write time-out), waiting on the stream; between attempts of a source that
  /// has no stream it polls the clock. ok, refused, or the last attempt's failure.
  hal::BaseStatus connect(hal::Micros timeout_us) noexcept override;
  /// O(1) plus one write; not_connected unless open, link_fault while reconnecting. The
  /// motors' state is restored after a reconnect.
  hal::BaseStatus enable_motors(bool on) noexcept override;
  /// VEL and RVEL, clamped; restarts the command watchdog. O(1) plus two writes.
  hal::BaseStatus set_velocity(float v_mps, float w_radps) noexcept override;
  /// O(1) plus one write.
  hal::BaseStatus stop() noexcept override;
  /// E-STOP and motors off. O(1) plus two writes.
  hal::BaseStatus emergency_stop() noexcept override;
  /// tick()s until a state newer than the last one returned arrives or `wait_us` passes (one
  /// tick at least). ok, timeout, link_fault (reconnecting: it ticked once), not_connected.
  /// O(bytes read + 1) per tick; allocates nothing.
  hal::BaseStatus poll(hal::RobotState& state, hal::Micros wait_us) noexcept override;
  /// What the robot said of itself at the newest handshake. O(1).
  hal::RobotIdentity identity() const noexcept override { return identity_; }
  /// The newest session's description (the configured model's before any). O(1).
  core::RobotDescription description() const noexcept override;
  /// The parameters the link is decoded with (the configured ones before any session). O(1).
  RobotParams params() const noexcept;
  /// The robot's CONFIG reply payload (empty if none), valid until the next tick. O(1).
  std::span<const std::uint8_t> config_packet() const noexcept;
  /// STOP, motors off and CLOSE when open, then releases the stream. O(1) plus three writes.
  void disconnect() noexcept override;

  /// Counters and the newest error, for probes and logs. O(1).
  LinkHealth health() const noexcept;

 private:
  void start_attempt(hal::Micros now) noexcept;
  void attempt_failed(hal::BaseStatus status, hal::Micros now) noexcept;
  hal::BaseStatus command_gate() const noexcept;
  void opened() noexcept;
  void service_open(hal::Micros wait_us) noexcept;
  void drop_stream() noexcept;
  void wait_between_attempts(hal::Micros now, hal::Micros wait_us) noexcept;
  void set_error(const char* prefix, const char* what) noexcept;
  /// The open session (call only while phase_ is open, or live_ >= 0).
  PioneerSession& open_session() noexcept { return *sessions_[static_cast<std::size_t>(live_)]; }
  PioneerSession* live() noexcept { return live_ < 0 ? nullptr : &*sessions_[static_cast<std::size_t>(live_)]; }
  const PioneerSession* live() const noexcept {
    return live_ < 0 ? nullptr : &*sessions_[static_cast<std::size_t>(live_)];
  }

  std::optional<SameStream> same_stream_;  ///< the source of the one-stream constructor
  StreamSource& source_;
  const hal::Clock& clock_;
  LinkTiming timing_;
  // Two sessions: the newest open one (its odometry and CONFIG carry into the next) and the
  // attempt under way. A PioneerSession holds its stream, so each attempt gets a new one.
  std::array<std::optional<PioneerSession>, 2> sessions_{};
  int live_ = -1;      ///< the slot of the newest session that opened (-1: none)
  int trying_ = -1;    ///< the slot of the handshake under way (-1: none)
  hal::ByteStream* stream_ = nullptr;  ///< acquired and not yet released
  LinkPhase phase_ = LinkPhase::disconnected;
  hal::BaseStatus connect_status_ = hal::BaseStatus::not_connected;
  hal::Micros connect_deadline_us_ = 0;
  hal::Micros next_attempt_us_ = 0;
  hal::RobotState state_{};
  hal::RobotIdentity identity_{};
  std::uint32_t returned_sequence_ = 0;
  std::uint32_t sequence_offset_ = 0;  ///< keeps state.sequence rising across reconnects
  bool want_motors_ = false;
  std::uint32_t faults_ = 0;
  std::uint32_t reconnects_ = 0;
  std::array<char, 256> last_error_{};
};

}  // namespace fastnav::pioneer
