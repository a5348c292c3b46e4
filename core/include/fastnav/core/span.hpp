#pragma once
// BoundedSpan<T>: a size-erased, caller-owned buffer of up to `capacity` elements, of which the
// first `size` are in use. The one span type of the core: a planner writes a path into one
// (PathSpan), the occupancy grid and the costmap list changed cells in one (CellSpan).
// Every call is O(1) (begin/end iterate the `size` elements), bounds-checked where it indexes,
// never throws and allocates nothing: access outside [0, size) gives nullptr, a push past the
// capacity is dropped and raises `overflow` ("more did not fit").
#include <cstdint>

namespace fastnav::core {

template <class T>
struct BoundedSpan {
  T* data = nullptr;
  std::uint32_t capacity = 0;
  std::uint32_t size = 0;
  bool overflow = false;  ///< a push() did not fit

  /// Empties the span (keeps the buffer). O(1).
  constexpr void clear() noexcept {
    size = 0;
    overflow = false;
  }
  /// Appends `v`; when full, stores nothing, sets `overflow` and returns false. O(1).
  constexpr bool push(const T& v) noexcept {
    if (size < capacity) {
      data[size++] = v;
      return true;
    }
    overflow = true;
    return false;
  }
  /// The element at `i`, or nullptr when i >= size. O(1).
  constexpr T* at(std::uint32_t i) noexcept { return i < size ? data + i : nullptr; }
  constexpr const T* at(std::uint32_t i) const noexcept { return i < size ? data + i : nullptr; }
  constexpr bool empty() const noexcept { return size == 0; }
  constexpr bool full() const noexcept { return size == capacity; }
  /// The elements in use, for range-for. O(1).
  constexpr T* begin() noexcept { return data; }
  constexpr T* end() noexcept { return data + size; }
  constexpr const T* begin() const noexcept { return data; }
  constexpr const T* end() const noexcept { return data + size; }
};

}  // namespace fastnav::core
