#pragma once
// A single-producer, single-consumer byte ring with its storage inside: the receive buffer an
// interrupt fills while the main loop is busy, and the transmit buffer it drains. One side
// only pushes, the other only pops; each index is written by one side alone, so neither needs
// a lock (std::atomic on 32-bit indices is a plain load/store plus a barrier on a Cortex-M).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fastnav::mcu {

/// Capacity: a power of two from 2 to 2^30 bytes, all of them usable (the indices run freely
/// and wrap modulo 2^32, so a full ring is told from an empty one without a spare slot).
template <std::size_t Capacity>
class ByteRing {
  static_assert(Capacity >= 2 && Capacity <= (std::size_t{1} << 30) && (Capacity & (Capacity - 1)) == 0,
                "ByteRing capacity must be a power of two from 2 to 2^30");

 public:
  static constexpr std::size_t kCapacity = Capacity;

  ByteRing() noexcept = default;
  /// An empty ring whose free-running indices start at `start` instead of 0: it behaves the
  /// same from any start, which is what lets a test cross the 2^32 wrap at once.
  explicit ByteRing(std::uint32_t start) noexcept : head_(start), tail_(start) {}

  /// Producer: stores `byte` unless the ring is full (then returns false and stores nothing).
  /// O(1), allocates nothing; safe in an interrupt handler.
  bool push(std::uint8_t byte) noexcept {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= Capacity) return false;
    storage_[head & kMask] = byte;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Producer: stores as many leading bytes of `bytes` as fit; returns how many. O(n).
  std::size_t push(std::span<const std::uint8_t> bytes) noexcept {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    const std::size_t room = Capacity - (head - tail_.load(std::memory_order_acquire));
    const std::size_t n = bytes.size() < room ? bytes.size() : room;
    for (std::size_t i = 0; i < n; ++i) storage_[(head + i) & kMask] = bytes[i];
    head_.store(head + static_cast<std::uint32_t>(n), std::memory_order_release);
    return n;
  }

  /// Consumer: takes the oldest byte into `byte`; false when empty. O(1), allocates nothing.
  bool pop(std::uint8_t& byte) noexcept {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    byte = storage_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Consumer: takes up to `out.size()` of the oldest bytes, in order; returns how many. O(n).
  std::size_t pop(std::span<std::uint8_t> out) noexcept {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    const std::size_t available = head_.load(std::memory_order_acquire) - tail;
    const std::size_t n = out.size() < available ? out.size() : available;
    for (std::size_t i = 0; i < n; ++i) out[i] = storage_[(tail + i) & kMask];
    tail_.store(tail + static_cast<std::uint32_t>(n), std::memory_order_release);
    return n;
  }

  /// Consumer: drops every byte pushed so far. O(1).
  void clear() noexcept { tail_.store(head_.load(std::memory_order_acquire), std::memory_order_release); }

  /// Bytes stored, as either side sees it now (the other side may change it at once). O(1).
  std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  bool empty() const noexcept { return size() == 0; }

 private:
  static constexpr std::uint32_t kMask = static_cast<std::uint32_t>(Capacity - 1);
  std::array<std::uint8_t, Capacity> storage_{};
  std::atomic<std::uint32_t> head_{0};  // written by the producer only
  std::atomic<std::uint32_t> tail_{0};  // written by the consumer only
};

}  // namespace fastnav::mcu
