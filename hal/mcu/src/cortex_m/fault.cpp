#include "fastnav/mcu/cortex_m/fault.hpp"

#include <cstddef>

namespace fastnav::mcu::cortex_m {
namespace {

// Survives a reset: RAM the board's linker script reserves as `fastnav_persistent_record`
// (kPersistentBytes of it), outside every section, so neither loaded nor zeroed. A power-on
// leaves it random (zero on QEMU), so it counts only while the magic word is right.
struct Persistent {
  std::uint32_t magic;
  std::uint32_t boots;
  FaultRecord fault;  // of the current boot, read by the next
};
constexpr std::size_t kPersistentBytes = 64;
static_assert(sizeof(Persistent) <= kPersistentBytes, "the linker script reserves 64 bytes for the record");
constexpr std::uint32_t kMagic = 0xFA570B07U;

}  // namespace
}  // namespace fastnav::mcu::cortex_m

extern "C" fastnav::mcu::cortex_m::Persistent fastnav_persistent_record;

namespace fastnav::mcu::cortex_m {
namespace {

Persistent& persistent = fastnav_persistent_record;

LastWords last_words = nullptr;
bool said = false;

volatile std::uint32_t& scb(std::uintptr_t address) noexcept { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kCfsr = 0xE000ED28U, kHfsr = 0xE000ED2CU, kMmfar = 0xE000ED34U, kBfar = 0xE000ED38U;
constexpr std::uintptr_t kAircr = 0xE000ED0CU;
constexpr std::uint32_t kAircrKey = 0x05FAU << 16, kAircrPriorityGroup = 0x7U << 8, kAircrSysResetReq = 1U << 2;

}  // namespace

BootRecord begin_boot() noexcept {
  if (persistent.magic != kMagic) persistent = Persistent{kMagic, 0, FaultRecord{}};
  persistent.boots = persistent.boots + 1;
  const BootRecord record{persistent.boots, persistent.fault};
  persistent.fault = FaultRecord{};
  return record;
}

const FaultRecord& record_fault(FaultKind kind, const ExceptionFrame* frame) noexcept {
  FaultRecord& f = persistent.fault;
  f.kind = kind;
  f.pc = frame != nullptr ? frame->pc : 0;
  f.lr = frame != nullptr ? frame->lr : 0;
  f.xpsr = frame != nullptr ? frame->xpsr : 0;
  f.cfsr = scb(kCfsr);
  f.hfsr = scb(kHfsr);
  f.mmfar = scb(kMmfar);
  f.bfar = scb(kBfar);
  return f;
}

void set_last_words(LastWords words) noexcept { last_words = words; }

void say_last_words() noexcept {
  if (said || last_words == nullptr) return;
  said = true;
  last_words();
}

void system_reset() noexcept {
  asm volatile("dsb" ::: "memory");
  scb(kAircr) = kAircrKey | (scb(kAircr) & kAircrPriorityGroup) | kAircrSysResetReq;
  asm volatile("dsb" ::: "memory");
  for (;;) asm volatile("nop");
}

}  // namespace fastnav::mcu::cortex_m
