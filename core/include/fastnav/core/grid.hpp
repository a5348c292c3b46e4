#pragma once
// A fixed-capacity grid of cell costs. Storage lives in the object; the runtime size may be
// anything up to the capacity. A one-cell border of lethal cells surrounds the map in memory,
// so neighbour code needs no bounds checks (see GridView::index).
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/span.hpp"

namespace fastnav::core {

/// A cell coordinate: x is the column, y the row from the top-left (as in Moving AI files).
struct CellXY {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend constexpr bool operator==(CellXY, CellXY) noexcept = default;
};

/// A caller-owned list of cells (span.hpp): the cells that changed, with `overflow` when more
/// did not fit (occupancy, costmap, replanners).
using CellSpan = BoundedSpan<CellXY>;
/// The same type under the name a planner's path buffer reads best with: cells, start first.
using PathSpan = BoundedSpan<CellXY>;

/// A size-erased, read-only view of a padded grid: what algorithms take, so they are not
/// templated on every capacity. `cells` points at the padded storage; stride = width + 2.
/// Every call is O(1) and allocates nothing.
struct GridView {
  const Cost* cells = nullptr;
  std::int32_t width = 0;
  std::int32_t height = 0;

  constexpr std::int32_t stride() const noexcept { return width + 2; }
  /// Number of cells including the border: the size of per-cell arrays indexed by index().
  constexpr std::size_t padded_cells() const noexcept {
    return static_cast<std::size_t>(width + 2) * static_cast<std::size_t>(height + 2);
  }
  constexpr bool contains(CellXY c) const noexcept { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  /// Padded index of an in-map cell. O(1).
  constexpr std::uint32_t index(CellXY c) const noexcept {
    return static_cast<std::uint32_t>((c.y + 1) * stride() + (c.x + 1));
  }
  constexpr CellXY cell(std::uint32_t index) const noexcept {
    const auto s = static_cast<std::uint32_t>(stride());
    return {static_cast<std::int32_t>(index % s) - 1, static_cast<std::int32_t>(index / s) - 1};
  }
  /// Cost at an in-map cell; out-of-map cells read as lethal. O(1).
  constexpr Cost at(CellXY c) const noexcept { return contains(c) ? cells[index(c)] : cost::lethal; }
};

/// Status of a grid resize.
enum class GridStatus : std::uint8_t { ok, too_large, empty };

/// Grid<MaxWidth, MaxHeight>: a map of up to MaxWidth x MaxHeight cells, (MaxWidth+2)*(MaxHeight+2)
/// bytes inside the object. Allocates nothing; every call is O(1) unless noted.
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
class Grid {
  static_assert(MaxWidth > 0 && MaxHeight > 0, "a grid needs a positive capacity");

 public:
  static constexpr std::int32_t max_width = MaxWidth;
  static constexpr std::int32_t max_height = MaxHeight;
  static constexpr std::size_t capacity_padded = static_cast<std::size_t>(MaxWidth + 2) * (MaxHeight + 2);

  /// Sets the size and fills every cell with `fill`; the border is set lethal. O(width*height).
  /// All-or-nothing: on an error the grid keeps its previous size and contents.
  GridStatus resize(std::int32_t width, std::int32_t height, Cost fill = cost::free_space) noexcept {
    if (width <= 0 || height <= 0) return GridStatus::empty;
    if (width > MaxWidth || height > MaxHeight) return GridStatus::too_large;
    width_ = width;
    height_ = height;
    const GridView v = view();
    for (std::size_t i = 0; i < v.padded_cells(); ++i) cells_[i] = fill;
    for (std::int32_t x = -1; x <= width; ++x) {
      cells_[v.index({x, -1})] = cost::lethal;
      cells_[v.index({x, height})] = cost::lethal;
    }
    for (std::int32_t y = 0; y < height; ++y) {
      cells_[v.index({-1, y})] = cost::lethal;
      cells_[v.index({width, y})] = cost::lethal;
    }
    return GridStatus::ok;
  }

  std::int32_t width() const noexcept { return width_; }
  std::int32_t height() const noexcept { return height_; }
  bool contains(CellXY c) const noexcept { return view().contains(c); }
  Cost at(CellXY c) const noexcept { return view().at(c); }
  /// Writes an in-map cell; returns false (and writes nothing) outside the map.
  bool set(CellXY c, Cost value) noexcept {
    if (!contains(c)) return false;
    cells_[view().index(c)] = value;
    return true;
  }
  GridView view() const noexcept { return GridView{cells_.data(), width_, height_}; }

 private:
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::array<Cost, capacity_padded> cells_{};
};

}  // namespace fastnav::core
