#pragma once
// Sonar occupancy: per-cell log-odds in fixed point, updated by an inverse sonar model.
//
// The model is the cone model of the ROS range_sensor_layer (itself after Elfes and Moravec):
// cells of the cone nearer than the echo gain free evidence, cells on the arc at the echo gain
// occupied evidence, and both are weighted by the angle from the beam axis, because a wide
// Polaroid-type cone (25 deg) would otherwise smear every wall along its whole arc. A
// max-range reading (no echo) only clears. Chosen over Borenstein-Koren HIMM, which updates
// one cell on the axis per reading: with eight sonars at 10 Hz on a moving robot HIMM needs
// many more sweeps to see an obstacle, while the cone model's arcs from different poses
// intersect on the true surface within a few sweeps.
//
// Log-odds are int8 in tenths of a nat, clamped, so a cell that reached certainty is always
// cleared again by a bounded number of contrary readings (and the other way round).
#include <array>
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/sonar.hpp"

namespace fastnav::core {

using LogOdds = std::int8_t;  ///< tenths of a nat: 0 is p = 0.5, +10 is p = 0.73, -10 is p = 0.27

enum class CellState : std::uint8_t { unknown, free_space, occupied };

/// Parameters of the inverse model (defaults for the Pioneer 2DX at 10 cm cells).
struct InverseSonarModel {
  // Tuned with `fastnav occupancy-eval` (room and office, seeds 1-4): precision 0.94-0.95,
  // recall 0.98-0.99. A wide arc or a strong hit marks the free cells in front of walls seen
  // obliquely (the echo comes from the cone's edge, the arc's middle is in free space).
  float arc_half_width_m = 0.03F;  ///< cells within this of the echo's cell are on the occupied arc
  LogOdds hit = 6;                 ///< evidence of one echo for a cell on the beam axis (0.6 nat)
  LogOdds miss = -10;              ///< evidence of one pass through a cell on the axis (-1 nat)
  float edge_weight = 0.25F;       ///< the weight at the cone's edge (1 on the axis, quadratic between)
  float hit_fraction = 0.15F;      ///< echoes mark only cells within this fraction of the half-angle
  LogOdds clamp_min = -30;         ///< p >= 0.05: a free cell can be marked again within a few echoes
  LogOdds clamp_max = 30;          ///< p <= 0.95: an obstacle can be cleared within a few passes
  LogOdds occupied_at = 10;        ///< log-odds at or above: occupied
  LogOdds free_at = -10;           ///< log-odds at or below: free
};

template <std::uint32_t Capacity>
struct CellList {  // storage for a CellSpan (grid.hpp) inside the object
  std::array<CellXY, Capacity> cells{};
  CellSpan span() noexcept { return CellSpan{cells.data(), Capacity, 0, false}; }
};

/// The algorithm over storage an OccupancyGrid<W, H> owns. Not templated on the capacity.
class OccupancyGridBase {
 public:
  OccupancyGridBase(const OccupancyGridBase&) = delete;
  OccupancyGridBase& operator=(const OccupancyGridBase&) = delete;

  /// Sets the size; every cell becomes unknown (log-odds 0). O(width * height). False (and
  /// nothing changed) when the size is empty or over the capacity.
  bool reset(std::int32_t width, std::int32_t height) noexcept;

  /// Integrates one reading taken from `sensor` (world frame `frame`). Appends to `changed`
  /// every cell whose state (unknown / free / occupied) changed; cells that do not fit set its
  /// overflow flag. Returns the number of cells updated.
  /// Time: O(cells in the cone's bounding box), at most ~1,000 for 5 m at 10 cm. Allocates nothing.
  std::uint32_t integrate(const GridFrame& frame, const Pose2& sensor, const SonarReading& reading,
                          const SonarParams& sonar, CellSpan& changed) noexcept;

  /// Marks a cell certainly occupied (a bumper contact): log-odds at the model's maximum.
  /// Appends it to `changed` if its state changed. O(1); false outside the map.
  bool mark_occupied(CellXY c, CellSpan& changed) noexcept;
  /// Forgets what was sensed within `radius_m` of `centre` (cells back to unknown), as a
  /// recovery that re-senses the robot's surroundings. Appends the cells whose state changed.
  /// O((2 r / resolution)^2). Allocates nothing.
  std::uint32_t forget_disc(const GridFrame& frame, const Vec2& centre, float radius_m, CellSpan& changed) noexcept;

  std::int32_t width() const noexcept { return width_; }
  std::int32_t height() const noexcept { return height_; }
  bool contains(CellXY c) const noexcept { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  /// O(1); 0 outside the map.
  LogOdds log_odds(CellXY c) const noexcept { return contains(c) ? cells_[index(c)] : LogOdds{0}; }
  /// O(1); unknown outside the map.
  CellState state(CellXY c) const noexcept { return classify(log_odds(c)); }
  CellState classify(LogOdds l) const noexcept {
    return l >= model_.occupied_at ? CellState::occupied : l <= model_.free_at ? CellState::free_space : CellState::unknown;
  }
  const InverseSonarModel& model() const noexcept { return model_; }
  void set_model(const InverseSonarModel& m) noexcept { model_ = m; }

 protected:
  OccupancyGridBase(LogOdds* cells, std::size_t capacity) noexcept : cells_(cells), capacity_(capacity) {}
  ~OccupancyGridBase() = default;

 private:
  std::size_t index(CellXY c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  LogOdds* cells_;
  std::size_t capacity_;
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  InverseSonarModel model_{};
};

namespace detail {
template <std::size_t Cells>
struct OccupancyStorage {
  std::array<LogOdds, Cells> cells{};
};
}  // namespace detail

/// OccupancyGrid<MaxWidth, MaxHeight>: one byte per cell inside the object. Allocates nothing.
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
class OccupancyGrid final : private detail::OccupancyStorage<static_cast<std::size_t>(MaxWidth) * MaxHeight>,
                            public OccupancyGridBase {
  using Storage = detail::OccupancyStorage<static_cast<std::size_t>(MaxWidth) * MaxHeight>;

 public:
  OccupancyGrid() noexcept : Storage(), OccupancyGridBase(Storage::cells.data(), Storage::cells.size()) {}
};

}  // namespace fastnav::core
