#pragma once
// The fast A*'s open list: an indexed 4-ary min-heap with decrease-key, plus a one-entry front
// slot. Keys are (f << 32) | ~g, so one integer compare orders by f and breaks ties toward the
// larger g. The front slot always holds a key no greater than any in the heap: the common grid
// case -- a successor that goes on toward the goal with the same f -- is expanded next without
// touching the heap. `Index` is the width of a cell number and of a heap slot number
// (uint32_t for FastAStar, uint16_t for CompactFastAStar): the operations and their order do
// not depend on it, so both planners pop the same cells. Storage is the caller's; allocates
// nothing; every operation is O(log n) or better for n cells in the list.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace fastnav::core::detail {

template <class Index>
class OpenList {
  static_assert(std::is_unsigned_v<Index>, "cell and slot indices are unsigned");

 public:
  static constexpr std::size_t arity = 4;
  static constexpr Index in_front = std::numeric_limits<Index>::max();  // pos_ value of the front slot's cell

  /// keys and cells: `capacity` heap slots (capacity < in_front); pos: one word per cell, the
  /// slot of an open cell (the list writes only the words of cells it holds, so the planner
  /// keeps g in the words of the other cells).
  OpenList(std::uint64_t* keys, Index* cells, std::uint32_t* pos, std::size_t capacity) noexcept
      : keys_(keys), cells_(cells), pos_(pos), capacity_(capacity) {}

  bool empty() const noexcept { return !has_front_ && size_ == 0; }
  /// No room for one more cell: push() would need a heap slot that is not there.
  bool full() const noexcept { return size_ == capacity_; }

  /// Adds a cell that is not in the list. O(log n).
  [[gnu::always_inline]] inline void push(std::uint64_t key, Index cell) noexcept {
    if (has_front_) {
      if (key < front_key_) {
        sift_up(size_++, front_key_, front_cell_);
        set_front(key, cell);
      } else {
        sift_up(size_++, key, cell);
      }
    } else if (size_ == 0 || key <= keys_[0]) {
      set_front(key, cell);
    } else {
      sift_up(size_++, key, cell);
    }
  }

  /// Lowers the key of a cell that is in the list. O(log n).
  [[gnu::always_inline]] inline void decrease(std::uint64_t key, Index cell) noexcept {
    const auto slot = static_cast<Index>(pos_[cell]);
    if (slot == in_front) {
      front_key_ = key;
    } else if (has_front_ && key < front_key_) {
      remove_slot(slot);
      sift_up(size_++, front_key_, front_cell_);
      set_front(key, cell);
    } else {
      sift_up(slot, key, cell);
    }
  }

  /// Removes and returns the cell with the least key, and its key in `key`. O(1) from the
  /// front slot, else O(log n).
  [[gnu::always_inline]] inline Index pop(std::uint64_t& key) noexcept {
    if (has_front_) {
      has_front_ = false;
      key = front_key_;
      return front_cell_;
    }
    key = keys_[0];
    const Index top = cells_[0];
    if (--size_ > 0) refill_root(keys_[size_], cells_[size_]);
    return top;
  }

  /// The key of an open cell, from the slot pos holds for it. O(1).
  [[gnu::always_inline]] inline std::uint64_t key_at(std::uint32_t slot) const noexcept {
    return slot == in_front ? front_key_ : keys_[slot];
  }

 private:
  void set_front(std::uint64_t key, Index cell) noexcept {
    front_key_ = key;
    front_cell_ = cell;
    has_front_ = true;
    pos_[cell] = in_front;
  }
  void place(std::size_t i, std::uint64_t key, Index cell) noexcept {
    keys_[i] = key;
    cells_[i] = cell;
    pos_[cell] = static_cast<std::uint32_t>(i);
  }
  void remove_slot(std::size_t i) noexcept {
    --size_;
    if (i == size_) return;
    const std::uint64_t k = keys_[size_];
    const Index c = cells_[size_];
    if (i > 0 && k < keys_[(i - 1) / arity]) {
      sift_up(i, k, c);
    } else {
      sift_down(i, k, c);
    }
  }
  void sift_up(std::size_t i, std::uint64_t key, Index cell) noexcept {
    while (i > 0) {
      const std::size_t p = (i - 1) / arity;
      if (key >= keys_[p]) break;
      place(i, keys_[p], cells_[p]);
      i = p;
    }
    place(i, key, cell);
  }
  // Pop's repair (Floyd's bottom-up sift): the hole at the root follows the least children down
  // to a leaf without comparing against the moved entry, which belongs near the bottom anyway;
  // then the entry rises from there. Fewer compares and no hard-to-predict early exit.
  void refill_root(std::uint64_t key, Index cell) noexcept {
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = arity * i + 1;
      if (first >= size_) break;
      const std::size_t best = least_child(first);
      place(i, keys_[best], cells_[best]);
      i = best;
    }
    sift_up(i, key, cell);
  }
  std::size_t least_child(std::size_t first) const noexcept {
    if (first + arity <= size_) {  // a full family: a branch-free tournament
      // Index arithmetic and an opaque mask, so the compiler cannot turn the picks into branches.
      const std::size_t a = first + static_cast<std::size_t>(keys_[first + 1] < keys_[first]);
      const std::size_t b = first + 2 + static_cast<std::size_t>(keys_[first + 3] < keys_[first + 2]);
      // The mask is of the native width (64-bit on x86-64, 32-bit on a Cortex-M).
      std::size_t pick_b = 0 - static_cast<std::size_t>(keys_[b] < keys_[a]);
      asm("" : "+r"(pick_b));
      return a ^ ((a ^ b) & pick_b);
    }
    std::size_t best = first;
    for (std::size_t c = first + 1; c < size_; ++c) best = keys_[c] < keys_[best] ? c : best;
    return best;
  }
  void sift_down(std::size_t i, std::uint64_t key, Index cell) noexcept {
    for (;;) {
      const std::size_t first = arity * i + 1;
      if (first >= size_) break;
      const std::size_t best = least_child(first);
      if (keys_[best] >= key) break;
      place(i, keys_[best], cells_[best]);
      i = best;
    }
    place(i, key, cell);
  }

  std::uint64_t* keys_;
  Index* cells_;
  std::uint32_t* pos_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  std::uint64_t front_key_ = 0;
  Index front_cell_ = 0;
  bool has_front_ = false;
};

}  // namespace fastnav::core::detail
