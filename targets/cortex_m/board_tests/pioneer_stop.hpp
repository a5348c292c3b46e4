#pragma once
// The last words the board tests install: a Pioneer STOP (command 29) as framed on the wire
// (shared/pioneer/PROTOCOL.md: FA FB, count 3, payload 0x1D, checksum 0x001D). The firmware
// builds the same bytes with hal/pioneer's encoder; the tests spell them out so the driver
// can look for them.
#include <array>
#include <cstdint>

namespace fastnav::cortex_m {
inline constexpr std::array<std::uint8_t, 6> kPioneerStop{0xFA, 0xFB, 0x03, 0x1D, 0x00, 0x1D};
}
