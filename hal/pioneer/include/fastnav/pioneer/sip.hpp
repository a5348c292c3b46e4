#pragma once
// The robot's packets: the standard server information packet (SIP, type 0x32 stopped / 0x33
// moving) with its optional tail, the SYNC2 identity reply and the CONFIG reply (type 0x20),
// in protocol units; the robot-side encoders and the client-side decoders. Every function
// here allocates nothing and never throws; string views point into the caller's buffers.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "fastnav/pioneer/commands.hpp"
#include "fastnav/pioneer/packet.hpp"

namespace fastnav::pioneer {

inline constexpr std::size_t kMaxSipSonars = 32;
/// Fixed part of a SIP: the type byte and 19 bytes of fields up to and including SONAR COUNT.
inline constexpr std::size_t kSipFixedSize = 20;
inline constexpr std::size_t kSipTailFieldCount = 9;
inline constexpr std::size_t kSipTailSize = 12;  ///< the 9 named tail fields
/// Bytes after FAULTFLAGS (later firmware fields this decoder does not name) are kept raw.
inline constexpr std::size_t kMaxSipTailExtra = kMaxPayload - kSipFixedSize - kSipTailSize;

struct SonarField {
  std::uint8_t number = 0;
  std::uint16_t range = 0;  ///< × RangeConvFactor mm
};

/// The tail after the sonar list; ARIA parses each field only while bytes remain.
struct SipTail {
  std::uint8_t grip_state = 0, anport = 0, analog = 0, digin = 0, digout = 0;
  std::uint16_t battery_x10 = 0;  ///< 0.1 V
  std::uint8_t charge_state = 0;
  std::int16_t rot_vel = 0;       ///< 0.1 deg/s
  std::uint16_t fault_flags = 0;
};

struct Sip {
  bool moving = false;            ///< type 0x33 (else 0x32)
  std::uint16_t xpos = 0, ypos = 0;  ///< 15-bit counters (× DistConvFactor mm)
  std::int16_t thpos = 0;         ///< 4096 per turn
  std::int16_t left_vel = 0, right_vel = 0;  ///< × VelConvFactor mm/s
  std::uint8_t battery = 0;       ///< 0.1 V
  std::uint16_t stall_bumpers = 0;
  std::int16_t control = 0;
  std::uint16_t flags = 0;
  std::uint8_t compass = 0;
  std::uint8_t sonar_count = 0;
  std::array<SonarField, kMaxSipSonars> sonars{};
  /// How many tail fields were present (0 = none, up to 9), in the order of SipTail.
  std::uint8_t tail_fields = 0;
  SipTail tail{};
  /// Raw bytes after FAULTFLAGS (only with all 9 tail fields), so a re-encode is exact.
  /// AMRISim sends 4 of them.
  std::uint8_t tail_extra_size = 0;
  std::array<std::uint8_t, kMaxSipTailExtra> tail_extra{};

  // STALL/BUMPERS and FLAGS bits.
  static constexpr std::uint16_t kLeftStall = 1U << 0, kRightStall = 1U << 8;
  static constexpr std::uint16_t kMotorsEnabled = 1U << 0, kEstop = 1U << 5;
  static constexpr std::uint16_t kSonarArraysMask = 0x1EU;
  std::uint8_t rear_bumpers() const noexcept { return static_cast<std::uint8_t>((stall_bumpers >> 1) & 0x7F); }
  std::uint8_t front_bumpers() const noexcept { return static_cast<std::uint8_t>((stall_bumpers >> 9) & 0x7F); }
};

enum class SipError : std::uint8_t { ok, not_a_sip, truncated, too_many_sonars };

/// Decodes a payload whose type byte is 0x32/0x33. not_a_sip for another type or an empty
/// payload; too_many_sonars if SONAR COUNT exceeds kMaxSipSonars; truncated if the fixed part,
/// a sonar pair or a tail field is cut. All-or-nothing: `out` is written only on ok.
/// O(n), n <= kMaxPayload; allocates nothing.
SipError decode_sip(std::span<const std::uint8_t> payload, Sip& out) noexcept;
/// Encodes a SIP into a frame: the first `sonar_count` sonars, the first `tail_fields` tail
/// fields, and tail_extra when all 9 are present. Empty frame if sonar_count > 32,
/// tail_fields > 9, tail_extra_size > kMaxSipTailExtra or the payload exceeds kMaxPayload.
/// O(n), allocates nothing.
Frame encode_sip(const Sip& sip) noexcept;

inline constexpr std::uint8_t kSync2Reply = 0x02;

/// The SYNC2 reply: type 2, then name, class, subclass, each NUL-terminated.
struct Identity {
  std::string_view name, robot_class, subclass;
};
/// Empty frame if a string holds a NUL or the payload exceeds kMaxPayload. O(n), no allocation.
Frame encode_sync2_reply(const Identity& id) noexcept;
/// Parses a SYNC2 reply; false if it is not type 2 or a string lacks its NUL (bytes after the
/// third NUL are ignored). The views point into `payload`; `out` is written only on true.
/// O(n), allocates nothing.
bool decode_sync2_reply(std::span<const std::uint8_t> payload, Identity& out) noexcept;

/// The CONFIG reply (type 0x20): every field of ARIA's layout (ArRobotConfigPacketReader) up
/// to the end of AMRISim's packet, in wire order. The defaults describe fastnav's simulated
/// Pioneer 2DX. Later firmware appends more fields (PDBPort, GyroRateLimit, ...): the decoder
/// ignores them and the encoder does not write them.
struct ConfigReply {
  std::string_view robot_type = "Pioneer", subtype = "p2dx", serial = "SIM";
  std::uint8_t four_mots = 0;
  std::uint16_t rot_veltop = 500, trans_veltop = 2200;            ///< deg/s, mm/s
  std::uint16_t rot_accel_top = 500, trans_accel_top = 2000;      ///< deg/s², mm/s²
  std::uint16_t pwm_max = 1000;
  std::string_view name = "fastnav-sim";
  std::uint8_t sip_cycle = 100;                                   ///< ms
  std::uint8_t host_baud = 0, aux_baud = 0;                       ///< 0 = 9600 ... 4 = 115200
  std::uint16_t gripper = 0, front_sonar = 1;
  std::uint8_t rear_sonar = 0;
  std::uint16_t low_battery = 0, rev_count = 0, watchdog = 2000;  ///< watchdog in ms
  std::uint8_t normal_mpacs = 0;
  std::uint16_t stall_val = 0, stall_count = 0, joy_vel = 0, joy_rot_vel = 0;
  std::uint16_t rot_vel_max = 500, trans_vel_max = 2200;
  std::uint16_t rot_accel = 300, rot_decel = 300, rot_kp = 40, rot_kv = 20, rot_ki = 0;
  std::uint16_t trans_accel = 300, trans_decel = 300, trans_kp = 40, trans_kv = 20, trans_ki = 0;
  std::uint8_t front_bumps = 5, rear_bumps = 5, charger = 0, sonar_cycle = 40;
  std::uint8_t reset_baud = 0;                                    ///< 2 = resets to 9600
  std::uint8_t gyro_type = 0;                                     ///< ARIA's HasGyro byte
  std::int16_t drift_factor = 0;
  std::uint8_t aux2_baud = 0, aux3_baud = 0;
  std::uint16_t ticks_mm = 0, shutdown_voltage = 0;
  std::string_view firmware_version = "fastnav";
  std::uint16_t gyro_cw = 0, gyro_ccw = 0;
  std::uint8_t kinematics_delay = 0;
  std::uint16_t lat_vel_top = 0, lat_accel_top = 0, lat_vel_max = 0, lat_accel = 0, lat_decel = 0;
  std::uint16_t powerbot_charge_threshold = 0;

  friend bool operator==(const ConfigReply&, const ConfigReply&) = default;
};

/// Empty frame if a string holds a NUL or the payload exceeds kMaxPayload. O(n), no allocation.
Frame encode_config_reply(const ConfigReply& config) noexcept;

enum class ConfigError : std::uint8_t { ok, not_a_config, truncated };
/// Decodes a CONFIG reply. The fields up to the firmware version string are required
/// (truncated otherwise); the later ones are read while bytes remain and are 0 when absent,
/// as ARIA reads them; a field cut in half is truncated; bytes after the last known field are
/// ignored. The views point into `payload`; `out` is written only on ok. O(n), no allocation.
ConfigError decode_config_reply(std::span<const std::uint8_t> payload, ConfigReply& out) noexcept;

/// Receives one CONFIG field: its name (the ConfigReply member's), and its number or, when
/// `is_text`, its text.
using ConfigFieldSink = void (*)(void* context, const char* name, std::int32_t number, std::string_view text, bool is_text);
/// Hands every field of `config` to `sink`, in wire order. O(fields); allocates nothing.
void visit_config_reply(const ConfigReply& config, ConfigFieldSink sink, void* context) noexcept;

}  // namespace fastnav::pioneer
