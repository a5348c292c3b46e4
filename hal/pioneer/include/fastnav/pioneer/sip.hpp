#pragma once
// The standard server information packet (SIP, type 0x32 stopped / 0x33 moving), in protocol
// units, with its optional tail; the robot-side encoder and the client-side decoder.
#include <array>
#include <cstdint>
#include <span>

#include "fastnav/pioneer/commands.hpp"
#include "fastnav/pioneer/packet.hpp"

namespace fastnav::pioneer {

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
  std::array<SonarField, 32> sonars{};
  /// How many tail fields were present (0 = none, up to 9), in the order of SipTail.
  std::uint8_t tail_fields = 0;
  SipTail tail{};

  // STALL/BUMPERS and FLAGS bits.
  static constexpr std::uint16_t kLeftStall = 1U << 0, kRightStall = 1U << 8;
  static constexpr std::uint16_t kMotorsEnabled = 1U << 0, kEstop = 1U << 5;
  static constexpr std::uint16_t kSonarArraysMask = 0x1EU;
  std::uint8_t rear_bumpers() const noexcept { return static_cast<std::uint8_t>((stall_bumpers >> 1) & 0x7F); }
  std::uint8_t front_bumpers() const noexcept { return static_cast<std::uint8_t>((stall_bumpers >> 9) & 0x7F); }
};

enum class SipError : std::uint8_t { ok, not_a_sip, truncated, too_many_sonars };

/// Decodes a payload whose type byte is 0x32/0x33. truncated if the fixed part or a sonar
/// pair is cut; too_many_sonars if SONAR COUNT exceeds 32. O(n), allocates nothing.
SipError decode_sip(std::span<const std::uint8_t> payload, Sip& out) noexcept;
/// Encodes a SIP into a frame (only the first `sonar_count` sonars and `tail_fields` tail
/// fields). O(n).
Frame encode_sip(const Sip& sip) noexcept;

/// The SYNC2 reply: type 2, then name, class, subclass, each NUL-terminated.
struct Identity {
  std::string_view name, robot_class, subclass;
};
Frame encode_sync2_reply(const Identity& id) noexcept;
/// Parses a SYNC2 reply; false if it is not type 2 or a string lacks its NUL. The views point
/// into `payload`.
bool decode_sync2_reply(std::span<const std::uint8_t> payload, Identity& out) noexcept;

/// The CONFIG reply (type 0x20), the fields fastnav reads or writes; the rest of ARIA's layout
/// (see the recorded session) is written as the robot's defaults.
struct ConfigReply {
  std::string_view robot_type = "Pioneer", subtype = "p2dx", serial = "SIM";
  std::uint8_t four_mots = 0;
  std::uint16_t rot_veltop = 500, trans_veltop = 2200, rot_accel = 300, rot_decel = 300,
                rot_kp = 40, rot_kv = 20, rot_ki = 0, trans_accel = 300, trans_decel = 300,
                trans_kp = 40, trans_kv = 20, trans_ki = 0;
  std::uint8_t front_bumps = 5, rear_bumps = 5, charger = 0, sonar_cycle = 40;
  std::uint8_t host_baud = 0, aux_baud = 0;
  std::uint16_t gyro_type = 0, drift_factor = 0;
  std::uint16_t rot_vel_max = 500, trans_vel_max = 2200, rot_accel_top = 500,
                trans_accel_top = 2000;  // (mm/s/s, deg/s/s)
  std::string_view name = "fastnav-sim";
};
Frame encode_config_reply(const ConfigReply& config) noexcept;

}  // namespace fastnav::pioneer
