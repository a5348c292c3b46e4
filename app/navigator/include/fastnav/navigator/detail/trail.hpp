#pragma once
// Where the robot has been, one map position a cycle, oldest first: the ground a backup may
// retrace (backup_room.hpp). Bounded by its storage; when full it keeps the newer half, so
// the newest ground, the one a backup retraces, is always there. Allocates nothing.
#include <algorithm>
#include <cstddef>
#include <span>

#include "fastnav/core/geometry.hpp"

namespace fastnav::nav::detail {

class Trail {
 public:
  /// Empty, over `storage` (at least 2 positions). O(1).
  void reset(std::span<core::Vec2> storage) noexcept {
    buffer_ = storage;
    size_ = 0;
  }
  /// Appends `p`; a full trail first drops its older half. O(1) amortized, O(capacity) when full.
  void push(const core::Vec2& p) noexcept {
    if (buffer_.empty()) return;
    if (size_ == buffer_.size()) {
      const std::size_t keep = size_ / 2;
      std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(size_ - keep), buffer_.end(), buffer_.begin());
      size_ = keep;
    }
    buffer_[size_++] = p;
  }
  std::span<const core::Vec2> positions() const noexcept { return buffer_.first(size_); }

 private:
  std::span<core::Vec2> buffer_{};
  std::size_t size_ = 0;
};

}  // namespace fastnav::nav::detail
