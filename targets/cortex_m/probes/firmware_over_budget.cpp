// Link proof: linked with the firmware's own script (firmware/firmware.ld), an image one byte
// over the firmware's RAM budget (firmware_sizes.hpp) must fail to link: .bss of the budget
// less the stack and the fault record, plus one byte.
#include <array>
#include <cstdint>

#include "firmware_sizes.hpp"
#include "startup.hpp"

namespace {
constexpr std::size_t kFaultRecordBytes = 64;
std::array<std::uint8_t, fastnav::cortex_m::kFirmwareRamBytes - fastnav::cortex_m::kFirmwareStackBytes - kFaultRecordBytes + 1> big;
}  // namespace

int fastnav_main() noexcept {
  volatile std::uint8_t* p = big.data();
  for (std::size_t i = 0; i < big.size(); i += 4096) p[i] = static_cast<std::uint8_t>(i);
  return p[4096];
}
