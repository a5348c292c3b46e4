#pragma once
// The firmware's capacities and budgets: the largest map it takes, the controller's storage
// sized for it, the links' speeds and the watchdog. firmware.ld holds the RAM and stack
// figures too and fails the link beyond them.
#include <cstddef>
#include <cstdint>

#include "fastnav/hal/time.hpp"
#include "fastnav/navigator/storage.hpp"
#include "paper_room.hpp"

namespace fastnav::cortex_m {

/// Maps up to this many cells a side: the paper room (60 x 80) and uploads as large.
inline constexpr std::int32_t kFirmwareMapSide = 80;
/// 1024 cycles of trail (102 s at the Pioneer's 100 ms; a longer run keeps the newer half),
/// 256 bumper contact cells.
struct FirmwareCapacities : nav::StorageCapacities<kFirmwareMapSide> {
  static constexpr std::uint32_t trail = 1024;
  static constexpr std::uint32_t contacts = 256;
};
using FirmwareStorage = nav::NavigatorStorage<kFirmwareMapSide, FirmwareCapacities>;
static_assert(kFirmwareMapSide >= kRoomWidth && kFirmwareMapSide >= kRoomHeight, "the default room fits");

inline constexpr std::size_t kFirmwareRamBytes = 1024 * 1024;
inline constexpr std::size_t kFirmwareStackBytes = 16 * 1024;

/// UART0: the Pioneer's own default; UART1: the host link.
inline constexpr std::uint32_t kRobotBaud = 9600;
inline constexpr std::uint32_t kHostBaud = 115200;
/// A main loop that does not come round for this long resets the board (a control cycle
/// waits at most ~2 SIP periods for the robot, and a plan on the room takes milliseconds).
inline constexpr hal::Micros kWatchdogTimeoutUs = 2 * hal::kMicrosPerSecond;

}  // namespace fastnav::cortex_m
