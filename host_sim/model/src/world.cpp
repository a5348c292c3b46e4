#include "fastnav/host_sim/model/world.hpp"

#include <algorithm>
#include <cmath>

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

std::optional<World> World::copy_of(const core::GridView& map, const core::GridFrame& frame) {
  auto grid = std::make_unique<WorldGrid>();
  if (grid->resize(map.width, map.height) != core::GridStatus::ok) return std::nullopt;
  for (std::int32_t y = 0; y < map.height; ++y)
    for (std::int32_t x = 0; x < map.width; ++x) grid->set({x, y}, map.at({x, y}));
  return World(std::move(grid), frame);
}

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

}  // namespace fastnav::host_sim
