#pragma once
// D* Lite's priority queue: an indexed 4-ary min-heap over (k1, k2) keys with insert, update
// (the key may go up or down), remove and pop. Unlike the fast A*'s open list, D* Lite moves
// keys in both directions and takes vertices out of the middle, so this is a separate heap.
// Storage is the caller's; allocates nothing.
#include <cstddef>
#include <cstdint>

#include "fastnav/core/dstar_lite.hpp"

namespace fastnav::core::detail {

/// D* Lite's two-part key, compared lexicographically.
struct DStarKey {
  std::uint64_t k1 = 0;
  std::uint32_t k2 = 0;
  friend constexpr bool operator<(DStarKey a, DStarKey b) noexcept {
    return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2);
  }
};

class DStarQueue {
 public:
  static constexpr std::size_t arity = 4;
  static constexpr std::uint32_t absent = 0xFFFFFFFFU;  // pos value of a vertex not in the heap

  /// `entries`: `capacity` slots; `pos`: one per cell, which the caller keeps at `absent` for
  /// every vertex not in the queue (D* Lite resets it lazily, with the vertex's g and rhs).
  /// `size` is the caller's, so the queue outlives this view of it between replans.
  DStarQueue(DStarQueueEntry* entries, std::uint32_t* pos, std::size_t capacity, std::size_t& size) noexcept
      : entries_(entries), pos_(pos), capacity_(capacity), size_(size) {}

  bool empty() const noexcept { return size_ == 0; }
  bool full() const noexcept { return size_ == capacity_; }
  std::size_t size() const noexcept { return size_; }
  /// Forgets every entry (the caller resets pos). O(1).
  void clear() noexcept { size_ = 0; }
  bool contains(std::uint32_t cell) const noexcept { return pos_[cell] != absent; }

  /// The least key; {max, max} when empty, which no vertex's key reaches. O(1).
  DStarKey top_key() const noexcept { return size_ == 0 ? DStarKey{~std::uint64_t{0}, ~std::uint32_t{0}} : key_of(entries_[0]); }
  /// The vertex with the least key; only when not empty. O(1).
  std::uint32_t top() const noexcept { return entries_[0].cell; }

  /// Adds a vertex that is not in the queue; only when not full. O(log n).
  void insert(std::uint32_t cell, DStarKey key) noexcept { sift_up(size_++, {key.k1, key.k2, cell}); }
  /// Changes the key of a vertex in the queue, up or down. O(log n).
  void update(std::uint32_t cell, DStarKey key) noexcept {
    const std::size_t i = pos_[cell];
    const DStarKey old = key_of(entries_[i]);
    if (key < old) {
      sift_up(i, {key.k1, key.k2, cell});
    } else {
      sift_down(i, {key.k1, key.k2, cell});
    }
  }
  /// Takes a vertex in the queue out of it. O(log n).
  void remove(std::uint32_t cell) noexcept {
    const std::size_t i = pos_[cell];
    pos_[cell] = absent;
    if (--size_ == i) return;
    const DStarQueueEntry last = entries_[size_];
    if (i > 0 && key_of(last) < key_of(entries_[(i - 1) / arity])) {
      sift_up(i, last);
    } else {
      sift_down(i, last);
    }
  }

 private:
  static DStarKey key_of(const DStarQueueEntry& e) noexcept { return {e.k1, e.k2}; }
  void place(std::size_t i, const DStarQueueEntry& e) noexcept {
    entries_[i] = e;
    pos_[e.cell] = static_cast<std::uint32_t>(i);
  }
  void sift_up(std::size_t i, const DStarQueueEntry& e) noexcept {
    const DStarKey k = key_of(e);
    while (i > 0) {
      const std::size_t p = (i - 1) / arity;
      if (!(k < key_of(entries_[p]))) break;
      place(i, entries_[p]);
      i = p;
    }
    place(i, e);
  }
  void sift_down(std::size_t i, const DStarQueueEntry& e) noexcept {
    const DStarKey k = key_of(e);
    for (;;) {
      const std::size_t first = arity * i + 1;
      if (first >= size_) break;
      const std::size_t end = first + arity < size_ ? first + arity : size_;
      std::size_t best = first;
      for (std::size_t c = first + 1; c < end; ++c) best = key_of(entries_[c]) < key_of(entries_[best]) ? c : best;
      if (!(key_of(entries_[best]) < k)) break;
      place(i, entries_[best]);
      i = best;
    }
    place(i, e);
  }

  DStarQueueEntry* entries_;
  std::uint32_t* pos_;
  std::size_t capacity_;
  std::size_t& size_;
};

}  // namespace fastnav::core::detail
