// An image that returns 7: the test that runs it expects QEMU's exit status to be 7, so a
// status lost on the way (SYS_EXIT instead of SYS_EXIT_EXTENDED, say) cannot pass as success.
#include "semihosting.hpp"
#include "startup.hpp"

int fastnav_main() noexcept {
  fastnav::cortex_m::semihost_write("exit status probe: returning 7\n");
  return 7;
}
