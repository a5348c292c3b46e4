#include "fastnav/host_sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fastnav::host_sim {

namespace {
std::unique_ptr<WorldGrid> make_grid(std::int32_t width, std::int32_t height) {
  auto grid = std::make_unique<WorldGrid>();
  grid->resize(width, height, core::cost::free_space);
  return grid;
}

std::int32_t cells_for(float metres, float resolution) {
  const float n = std::round(metres / resolution);
  if (!(n >= 3.0F)) return 3;
  return n >= static_cast<float>(kMaxWorldSide) ? kMaxWorldSide : static_cast<std::int32_t>(n);
}
}  // namespace

World::World() : grid_(make_grid(1, 1)) {}

World::World(std::unique_ptr<WorldGrid> grid, core::GridFrame frame) noexcept
    : grid_(std::move(grid)), frame_(frame) {}

World World::room(float width_m, float height_m, float resolution_m) {
  const float res = resolution_m > 0.0F ? resolution_m : 0.1F;
  const std::int32_t w = cells_for(width_m, res), h = cells_for(height_m, res);
  auto grid = make_grid(w, h);
  for (std::int32_t x = 0; x < w; ++x) {
    grid->set({x, 0}, core::cost::lethal);
    grid->set({x, h - 1}, core::cost::lethal);
  }
  for (std::int32_t y = 0; y < h; ++y) {
    grid->set({0, y}, core::cost::lethal);
    grid->set({w - 1, y}, core::cost::lethal);
  }
  core::GridFrame frame;
  frame.resolution_m = res;
  return World(std::move(grid), frame);
}

core::Vec2 World::size_m() const noexcept {
  return frame_.resolution_m * core::Vec2{static_cast<float>(grid_->width()), static_cast<float>(grid_->height())};
}

core::Vec2 World::centre_m() const noexcept { return frame_.origin_m + 0.5F * size_m(); }

bool World::contains(const core::Vec2& p) const noexcept {
  const core::Vec2 q = p - frame_.origin_m;
  const core::Vec2 s = size_m();
  return q.x() >= 0.0F && q.y() >= 0.0F && q.x() < s.x() && q.y() < s.y();
}

Contact World::disc_contact(const core::Vec2& centre, float radius_m) const noexcept {
  if (!centre.allFinite() || !(radius_m >= 0.0F)) return {true, centre};
  const core::GridView v = view();
  const float res = frame_.resolution_m;
  const core::CellXY lo = frame_.cell_of(centre - core::Vec2{radius_m, radius_m});
  const core::CellXY hi = frame_.cell_of(centre + core::Vec2{radius_m, radius_m});
  // Far outside the map the box would be huge: one cell of it outside is enough to know.
  if (lo.x < -1 || lo.y < -1 || hi.x > v.width || hi.y > v.height) return {true, centre};
  Contact best;
  float best_d2 = std::numeric_limits<float>::max();
  const float r2 = radius_m * radius_m;
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      if (v.at({x, y}) != core::cost::lethal) continue;
      const core::Vec2 corner = frame_.origin_m + res * core::Vec2{static_cast<float>(x), static_cast<float>(y)};
      const core::Vec2 nearest = centre.cwiseMax(corner).cwiseMin(corner + core::Vec2{res, res});
      const float d2 = (nearest - centre).squaredNorm();
      if (d2 < r2 && d2 < best_d2) {
        best_d2 = d2;
        best = {true, nearest};
      }
    }
  }
  return best;
}

}  // namespace fastnav::host_sim
