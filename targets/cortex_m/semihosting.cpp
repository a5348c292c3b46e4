#include "semihosting.hpp"

namespace fastnav::cortex_m {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysElapsed = 0x30;
constexpr std::uint32_t kSysTickFreq = 0x31;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t semihost(std::uint32_t operation, const void* argument) noexcept {
  std::uint32_t result = 0;
  asm volatile(
      "mov r0, %1\n\t"
      "mov r1, %2\n\t"
      "bkpt 0xAB\n\t"
      "mov %0, r0"
      : "=r"(result)
      : "r"(operation), "r"(argument)
      : "r0", "r1", "memory");
  return result;
}

}  // namespace

void semihost_write(const char* text) noexcept { (void)semihost(kSysWrite0, text); }

bool semihost_elapsed(std::uint64_t& ticks, std::uint32_t& ticks_per_second) noexcept {
  std::uint32_t block[2] = {0, 0};  // low word first
  if (semihost(kSysElapsed, block) != 0) return false;
  const std::uint32_t frequency = semihost(kSysTickFreq, nullptr);
  if (frequency == 0 || frequency == 0xFFFFFFFFU) return false;
  ticks = (static_cast<std::uint64_t>(block[1]) << 32) | block[0];
  ticks_per_second = frequency;
  return true;
}

void semihost_exit(std::uint32_t status) noexcept {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, status};
  (void)semihost(kSysExitExtended, block);
  for (;;) asm volatile("wfi");  // not reached under a debugger or QEMU
}

Line& Line::text(const char* s) noexcept {
  while (*s != '\0') put(*s++);
  return *this;
}

Line& Line::number(std::uint32_t v) noexcept {
  char digits[10];
  std::uint32_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10U);
    v /= 10U;
  } while (v != 0);
  while (n > 0) put(digits[--n]);
  return *this;
}

Line& Line::hex(std::uint32_t v) noexcept {
  text("0x");
  for (int shift = 28; shift >= 0; shift -= 4) put("0123456789abcdef"[(v >> shift) & 0xFU]);
  return *this;
}

void Line::emit() noexcept {
  buffer_[size_++] = '\n';
  buffer_[size_] = '\0';
  semihost_write(buffer_);
  size_ = 0;
}

}  // namespace fastnav::cortex_m
