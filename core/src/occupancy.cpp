#include "fastnav/core/occupancy.hpp"

#include <algorithm>
#include <cmath>

#include "cone.hpp"

namespace fastnav::core {

bool OccupancyGridBase::reset(std::int32_t width, std::int32_t height) noexcept {
  if (width <= 0 || height <= 0) return false;
  const auto cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (cells > capacity_) return false;
  width_ = width;
  height_ = height;
  for (std::size_t i = 0; i < cells; ++i) cells_[i] = 0;
  return true;
}

std::uint32_t OccupancyGridBase::integrate(const GridFrame& frame, const Pose2& sensor, const SonarReading& reading,
                                           const SonarParams& sonar, CellSpan& changed) noexcept {
  if (!detail::usable(frame, sensor, sonar.max_range_m) || !std::isfinite(reading.range_m)) return 0;
  const float res = frame.resolution_m;
  const float half_cell = 0.5F * res;
  const float echo = std::clamp(reading.range_m, 0.0F, sonar.max_range_m);
  // An echo comes from the face of a cell, whose centre lies half a cell further on.
  const float arc_centre = echo + half_cell;
  const float reach = reading.echo ? arc_centre + model_.arc_half_width_m : sonar.max_range_m;
  // A cell is passed through when all of it lies before the echo (before max range, no echo).
  const float free_until = (reading.echo ? echo : sonar.max_range_m) + 1e-4F;

  const detail::CellBox box = detail::cone_box(frame, width_, height_, sensor, sonar.half_angle_rad, reach);
  const Vec2 axis = direction(sensor.heading);
  const float cos_half = std::cos(sonar.half_angle_rad);
  const float sin2_half = 1.0F - cos_half * cos_half;
  const float hit_limit = model_.hit_fraction * model_.hit_fraction;
  std::uint32_t updated = 0;
  const float reach2 = reach * reach;
  const float cos2_half = cos_half * cos_half;
  for (std::int32_t y = box.y0; y <= box.y1; ++y) {
    for (std::int32_t x = box.x0; x <= box.x1; ++x) {
      const Vec2 u = frame.center_of({x, y}) - sensor.position;
      // Reach and cone tests on squares first: most cells of the box fail one, with no sqrt.
      const float d2 = u.squaredNorm();
      const float along = u.dot(axis);
      if (d2 > reach2 || d2 < 1e-12F || along <= 0.0F || along * along < cos2_half * d2) continue;
      const float d = std::sqrt(d2);
      const float cos_t = along / d;
      // Weight by the angle from the axis: 1 on it, edge_weight at the cone's edge.
      const float off_axis = std::min(1.0F, (1.0F - cos_t * cos_t) / sin2_half);
      const float weight = 1.0F - (1.0F - model_.edge_weight) * off_axis;
      int delta = 0;
      if (reading.echo && std::fabs(d - arc_centre) <= model_.arc_half_width_m) {
        if (off_axis > hit_limit) continue;  // an echo says little about the cone's flanks
        delta = std::max(1, static_cast<int>(std::lround(model_.hit * weight)));
      } else if (d + half_cell <= free_until) {
        delta = std::min(-1, static_cast<int>(std::lround(model_.miss * weight)));
      } else {
        continue;
      }
      LogOdds& cell = cells_[index({x, y})];
      const LogOdds before = cell;
      cell = static_cast<LogOdds>(std::clamp(before + delta, int{model_.clamp_min}, int{model_.clamp_max}));
      ++updated;
      if (classify(before) != classify(cell)) changed.push({x, y});
    }
  }
  return updated;
}

bool OccupancyGridBase::mark_occupied(CellXY c, CellSpan& changed) noexcept {
  if (!contains(c)) return false;
  LogOdds& cell = cells_[index(c)];
  const CellState before = classify(cell);
  cell = model_.clamp_max;
  if (before != classify(cell)) changed.push(c);
  return true;
}

std::uint32_t OccupancyGridBase::forget_disc(const GridFrame& frame, const Vec2& centre, float radius_m,
                                             CellSpan& changed) noexcept {
  if (!(radius_m >= 0.0F) || !std::isfinite(centre.x()) || !std::isfinite(centre.y())) return 0;
  const Vec2 span{radius_m, radius_m};
  const CellXY lo = frame.cell_of(centre - span), hi = frame.cell_of(centre + span);
  std::uint32_t forgotten = 0;
  for (std::int32_t y = std::max(lo.y, std::int32_t{0}); y <= std::min(hi.y, height_ - 1); ++y) {
    for (std::int32_t x = std::max(lo.x, std::int32_t{0}); x <= std::min(hi.x, width_ - 1); ++x) {
      if ((frame.center_of({x, y}) - centre).norm() > radius_m) continue;
      LogOdds& cell = cells_[index({x, y})];
      if (cell == 0) continue;
      if (classify(cell) != CellState::unknown) changed.push({x, y});
      cell = 0;
      ++forgotten;
    }
  }
  return forgotten;
}

}  // namespace fastnav::core
