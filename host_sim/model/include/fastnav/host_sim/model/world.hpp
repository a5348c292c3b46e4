#pragma once
// The simulator's ground truth: a grid of lethal (wall/obstacle) and free cells with its
// metric frame. It may hold obstacles the controller's map lacks; the model collides with it
// and the sonars see it. Host code: the up-to-1024x1024 grid lives on the heap.
#include <cstdint>
#include <memory>
#include <optional>

#include "fastnav/core/disc_contact.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"

namespace fastnav::host_sim {

inline constexpr std::int32_t kMaxWorldSide = 1024;
using WorldGrid = core::Grid<kMaxWorldSide, kMaxWorldSide>;

/// The nearest obstacle to a footprint, if any cell overlaps it.
using Contact = core::DiscContact;

class World {
 public:
  /// An empty 1 x 1-cell world (free), resolution 0.1 m. Allocates the grid (~1 MB).
  World();
  /// Takes a grid and its frame. `grid` must not be null.
  World(std::unique_ptr<WorldGrid> grid, core::GridFrame frame) noexcept;

  /// A closed rectangular room of `width_m` x `height_m`: the outermost ring of cells is
  /// lethal, the rest free; origin at (0, 0). Sizes are rounded to whole cells (at least 3)
  /// and capped at kMaxWorldSide. O(cells).
  static World room(float width_m, float height_m, float resolution_m = 0.1F);
  /// A world of `map`'s cells (any cost above free_space but below lethal is free to drive on,
  /// as the model only collides with lethal cells) in `frame`; nullopt when the map is wider
  /// or taller than kMaxWorldSide. O(cells).
  static std::optional<World> copy_of(const core::GridView& map, const core::GridFrame& frame);

  core::GridView view() const noexcept { return grid_->view(); }
  const core::GridFrame& frame() const noexcept { return frame_; }
  /// Write access, e.g. to add obstacles the controller's map does not have.
  WorldGrid& grid() noexcept { return *grid_; }
  const WorldGrid& grid() const noexcept { return *grid_; }
  /// Width and height in metres. O(1).
  core::Vec2 size_m() const noexcept;
  /// The middle of the world, metres. O(1).
  core::Vec2 centre_m() const noexcept;
  /// True when `p` lies inside the grid's extent. O(1).
  bool contains(const core::Vec2& p) const noexcept;

  /// Whether a disc of `radius_m` at `centre` overlaps a lethal cell or leaves the grid (the
  /// outside counts as lethal), and where the nearest such cell is (core::disc_contact).
  /// O((2 r / resolution)^2): 36 cells for the 250 mm robot at 10 cm. Allocates nothing.
  Contact disc_contact(const core::Vec2& centre, float radius_m) const noexcept {
    return core::disc_contact(view(), frame_, centre, radius_m);
  }
  bool disc_free(const core::Vec2& centre, float radius_m) const noexcept { return !disc_contact(centre, radius_m).hit; }

 private:
  std::unique_ptr<WorldGrid> grid_;
  core::GridFrame frame_{};
};

}  // namespace fastnav::host_sim
