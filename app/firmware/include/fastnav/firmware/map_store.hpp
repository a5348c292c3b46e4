#pragma once
// Where the firmware keeps the known map the host uploads: a fixed-capacity grid in the
// object, behind a size-erased interface so the host link's service is not templated on every
// capacity (ETL style). Allocates nothing.
#include <cstdint>

#include "fastnav/core/grid.hpp"

namespace fastnav::firmware {

class MapStore {
 public:
  virtual ~MapStore() = default;
  /// The largest side the store holds, in cells. O(1).
  virtual std::int32_t max_side() const noexcept = 0;
  /// Sets the size and fills every cell with `fill` (all-or-nothing). O(width * height).
  virtual core::GridStatus resize(std::int32_t width, std::int32_t height, core::Cost fill) noexcept = 0;
  /// Writes cell `c` (false outside the map). O(1).
  virtual bool set(core::CellXY c, core::Cost value) noexcept = 0;
  /// The map as it is now. O(1).
  virtual core::GridView view() const noexcept = 0;
};

/// A MapStore of up to MaxSide x MaxSide cells, (MaxSide + 2)^2 bytes inside the object.
template <std::int32_t MaxSide>
class GridMapStore final : public MapStore {
 public:
  std::int32_t max_side() const noexcept override { return MaxSide; }
  core::GridStatus resize(std::int32_t width, std::int32_t height, core::Cost fill) noexcept override {
    return grid_.resize(width, height, fill);
  }
  bool set(core::CellXY c, core::Cost value) noexcept override { return grid_.set(c, value); }
  core::GridView view() const noexcept override { return grid_.view(); }

 private:
  core::Grid<MaxSide, MaxSide> grid_;
};

}  // namespace fastnav::firmware
