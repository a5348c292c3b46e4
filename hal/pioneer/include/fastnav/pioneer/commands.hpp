#pragma once
// Pioneer client command numbers (P2OS/AROS/ARCOS) and robot packet types.
#include <cstdint>

namespace fastnav::pioneer {

enum class Command : std::uint8_t {
  pulse = 0, open = 1, close = 2, polling = 3, enable = 4, seta = 5, setv = 6, seto = 7,
  move = 8, rotate = 9, setrv = 10, vel = 11, head = 12, dhead = 13, say = 15, config = 18,
  encoder = 19, rvel = 21, dchead = 22, setra = 23, sonar = 28, stop = 29, digout = 30,
  vel2 = 32, gripper = 33, adsel = 35, iorequest = 40, bumpstall = 44, joydrive = 47,
  sonarcycle = 48, hostbaud = 50, estop = 55, estall = 56, gyro = 58, batteryinfo = 62,
  reset = 253,
};

/// The three handshake packets share numbers with PULSE/OPEN/CLOSE: the robot tells them
/// apart by its state (not yet connected).
enum class Sync : std::uint8_t { sync0 = 0, sync1 = 1, sync2 = 2 };

/// Argument type bytes.
inline constexpr std::uint8_t kArgPositive = 0x3B;
inline constexpr std::uint8_t kArgNegative = 0x1B;
inline constexpr std::uint8_t kArgString = 0x2B;

/// Robot-to-client packet types.
inline constexpr std::uint8_t kSipStopped = 0x32;
inline constexpr std::uint8_t kSipMoving = 0x33;
inline constexpr std::uint8_t kConfigReply = 0x20;

constexpr bool is_standard_sip(std::uint8_t type) noexcept {
  return type == kSipStopped || type == kSipMoving;
}

}  // namespace fastnav::pioneer
