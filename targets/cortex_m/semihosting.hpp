#pragma once
// Arm semihosting (the debugger's, here QEMU's, console and exit): `bkpt 0xAB` with the
// operation in r0 and its argument block in r1. Only what the image needs.
#include <cstdint>

namespace fastnav::cortex_m {

/// SYS_WRITE0: prints a NUL-terminated string on the host's console.
void semihost_write(const char* text) noexcept;
/// SYS_ELAPSED and SYS_TICKFREQ: the host's monotonic time since the run began, in ticks of
/// `ticks_per_second` (QEMU: nanoseconds of its host clock). False if the debugger lacks them.
/// (SYS_CLOCK is no reference: QEMU answers it with its own process CPU time.)
bool semihost_elapsed(std::uint64_t& ticks, std::uint32_t& ticks_per_second) noexcept;
/// SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit: ends the run; QEMU exits with `status`.
[[noreturn]] void semihost_exit(std::uint32_t status) noexcept;

/// A line assembled without printf (the image links no C library), then written at once.
class Line {
 public:
  Line& text(const char* s) noexcept;
  Line& number(std::uint32_t v) noexcept;
  Line& hex(std::uint32_t v) noexcept;
  /// Writes the line with a newline and empties it.
  void emit() noexcept;

 private:
  char buffer_[160]{};
  std::uint32_t size_ = 0;
  void put(char c) noexcept {
    if (size_ + 2 < sizeof(buffer_)) buffer_[size_++] = c;
  }
};

}  // namespace fastnav::cortex_m
