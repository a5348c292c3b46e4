// Link proof: an image needing more than the 64 KiB of RAM (data + bss + stack) must fail to link.
#include <array>
#include <cstdint>

#include "startup.hpp"

namespace {
std::array<std::uint8_t, 62 * 1024> big;  // with the 4 KiB stack: over 64 KiB
}

int fastnav_main() noexcept {
  volatile std::uint8_t* p = big.data();
  for (std::size_t i = 0; i < big.size(); ++i) p[i] = static_cast<std::uint8_t>(i);
  return p[100];
}
