#pragma once
// The bridge's telemetry: a compact fixed-layout record (pose, motion, robot flags, the
// navigator's state and goal) carried in three classic CAN frames on ids BASE, BASE+1,
// BASE+2 (default 0x6F0), so a host reads it from the bus, or from a TCP side channel that
// carries the same frames as 16-byte SocketCAN records (stream_can_bus.hpp).
//
//   BASE+0 pose    [0..2] x mm, int24 LE   [3..5] y mm, int24 LE   [6..7] heading, int16 LE,
//                  pi/32768 rad per unit (-pi..pi)
//   BASE+1 motion  [0..1] v mm/s int16 LE  [2..3] w mrad/s int16 LE  [4] flags (TelemetryFlag)
//                  [5] battery 0.1 V (uint8)  [6] sequence (uint8)  [7] SIP age, 10 ms units
//                  (255: 2.55 s or more, or never)
//   BASE+2 state   [0] navigator state (NavigatorState)  [1] sequence (as in motion)
//                  [2..4] goal x mm int24 LE  [5..7] goal y mm int24 LE (both -2^23: no goal)
// One record is the three frames in this order with one sequence number; values saturate.
// Pure code: no I/O, no heap; every call O(1).
#include <array>
#include <cstdint>
#include <span>

#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/hal/telemetry_sink.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/pioneer/odometry.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::bridge {

inline constexpr std::uint32_t kDefaultTelemetryId = 0x6F0;

/// The navigator's states (app/navigator's NavState, same numbers), and unknown for a
/// producer that does not know them; defined with the sink interface (hal/telemetry_sink.hpp).
using NavigatorState = hal::NavigatorState;
const char* to_string(NavigatorState s) noexcept;

enum TelemetryFlag : std::uint8_t {
  kMotorsEnabled = 1U << 0,
  kEmergencyStopped = 1U << 1,
  kLeftStall = 1U << 2,
  kRightStall = 1U << 3,
  kMoving = 1U << 4,
  kLinkUp = 1U << 5,   ///< SIPs are arriving (one within the last second)
  kBumped = 1U << 6,   ///< a bumper segment is pressed
};

struct Telemetry {
  std::uint8_t sequence = 0;
  float x_m = 0, y_m = 0, heading_rad = 0;
  float v_mps = 0, w_radps = 0;
  std::uint8_t flags = 0;
  float battery_v = 0;
  hal::Micros sip_age_us = -1;  ///< age of the newest SIP when sent (-1: none yet)
  NavigatorState state = NavigatorState::unknown;
  bool has_goal = false;
  float goal_x_m = 0, goal_y_m = 0;
};

using TelemetryFrames = std::array<hal::CanFrame, 3>;
TelemetryFrames encode_telemetry(const Telemetry& t, std::uint32_t base_id = kDefaultTelemetryId, bool extended = false) noexcept;

struct TelemetryDecoderStats {
  std::uint64_t frames = 0;      ///< telemetry frames taken
  std::uint64_t records = 0;     ///< complete records
  std::uint64_t broken = 0;      ///< records abandoned (a frame missing or out of order)
  std::uint64_t malformed = 0;   ///< frames on the ids with a wrong length
};

class TelemetryDecoder {
 public:
  explicit TelemetryDecoder(std::uint32_t base_id = kDefaultTelemetryId, bool extended = false) noexcept
      : base_(base_id), extended_(extended) {}
  /// Takes one frame (others are ignored); true when it completed a record, then in `out`.
  bool on_frame(const hal::CanFrame& frame, Telemetry& out) noexcept;
  const TelemetryDecoderStats& stats() const noexcept { return stats_; }

 private:
  enum class Have : std::uint8_t { nothing, pose, motion };
  std::uint32_t base_;
  bool extended_;
  Have have_ = Have::nothing;
  Telemetry partial_{};
  TelemetryDecoderStats stats_{};
};

/// Watches one direction of a tunnelled Pioneer link (the robot's side of it) and keeps the
/// newest pose and state from the SIPs in it, as the client would (odometry unwrapped), in the
/// robot's own units: those of a model given here, or of the robot table's entry for the
/// class and subclass its SYNC2 reply names. Until it knows the robot it decodes no SIP (a
/// pose in the wrong units is worse than none). It only reads the bytes. No heap.
class SipWatcher {
 public:
  SipWatcher() noexcept = default;
  explicit SipWatcher(const pioneer::RobotParams& robot) noexcept : known_(true), fixed_(true) {
    interpreter_.set_params(robot);
  }
  /// Bytes that went through the relay at `now_us`. O(bytes).
  void feed(std::span<const std::uint8_t> bytes, hal::Micros now_us) noexcept;
  /// The newest state (stamp_us -1 before the first SIP).
  const hal::RobotState& state() const noexcept { return state_; }
  std::uint64_t sips() const noexcept { return sips_; }

 private:
  pioneer::PacketReader reader_{};
  pioneer::SipInterpreter interpreter_{};
  bool known_ = false;  ///< the robot's parameters are set
  bool fixed_ = false;  ///< given at construction, not learnt from SYNC2
  hal::RobotState state_{};
  std::uint64_t sips_ = 0;
};

/// A record from a robot state (pose, motion, flags), for a producer at `now_us`.
Telemetry telemetry_from_state(const hal::RobotState& state, hal::Micros now_us) noexcept;

}  // namespace fastnav::bridge
