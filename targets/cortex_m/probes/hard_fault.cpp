// An image without the board that faults: the startup's default fault path must report the
// fault through semihosting ("FAULT hard_fault") and exit 3, so a crash of the scenario image
// is a failure with its reason, never a hang or a pass.
#include "semihosting.hpp"
#include "startup.hpp"

int fastnav_main() noexcept {
  fastnav::cortex_m::semihost_write("hard fault probe: executing an undefined instruction\n");
  asm volatile("udf #0");
  return 0;
}
