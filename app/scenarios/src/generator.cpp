// The pieces the generated scenarios share (generator.hpp). Everything is drawn in whole 10 cm
// cells from core::Random, so a seed gives the same scenario everywhere.
#include "generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace fastnav::scenarios::detail {

namespace {
core::Vec2 centre_of_cell(std::int32_t x, std::int32_t y) { return frame_10cm().center_of({x, y}); }

float distance_to(const Box& b, const core::Vec2& p) {
  const float dx = std::max({b.x0 - p.x(), 0.0F, p.x() - b.x1});
  const float dy = std::max({b.y0 - p.y(), 0.0F, p.y() - b.y1});
  return std::sqrt(dx * dx + dy * dy);
}
}  // namespace

Box cells(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
  return {kCellM * static_cast<float>(x0), kCellM * static_cast<float>(y0),
          kCellM * static_cast<float>(x1), kCellM * static_cast<float>(y1)};
}

/// A box of `along` x `across` cells centred on a doorway [d, d + width) in a wall [w, w + 2)
/// whose cells run along x when `wall_along_x`.
Box doorway_closer(bool wall_along_x, std::int32_t w, std::int32_t d, std::int32_t width) {
  const std::int32_t a0 = d + 1, a1 = d + width - 1;  // 1 cell short each side: still impassable
  return wall_along_x ? cells(a0, w - 1, a1, w + 3) : cells(w - 1, a0, w + 3, a1);
}

// A room 6-12 m a side, split across its longer side by one or two walls with doorways.
Plan room_plan(Draw& d, bool walled_off) {
  Plan p;
  const std::int32_t width = d.between(60, 120), height = d.between(60, 120);
  p.layout.width_m = kCellM * static_cast<float>(width);
  p.layout.height_m = kCellM * static_cast<float>(height);
  const bool walls_vertical = width >= height;  // walls at fixed x when the room is wider than tall
  const std::int32_t length = walls_vertical ? width : height, span = walls_vertical ? height : width;
  const std::int32_t n_walls = length >= 90 ? d.between(1, 2) : 1;
  std::int32_t positions[2] = {0, 0};
  if (n_walls == 1) {
    positions[0] = length / 2 + d.between(-length / 8, length / 8);
  } else {
    positions[0] = length / 3 + d.between(-4, 4);
    positions[1] = 2 * length / 3 + d.between(-4, 4);
  }
  auto along = [&](std::int32_t a0, std::int32_t a1, std::int32_t s0, std::int32_t s1) {
    return walls_vertical ? cells(a0, s0, a1, s1) : cells(s0, a0, s1, a1);
  };
  // The start is on one side of all walls, the goal on the other; a walled-off goal has the
  // wall next to it with a single 1 m doorway, which a box then closes.
  const bool start_first = d.one_in(2);
  const std::int32_t goal_wall = start_first ? n_walls - 1 : 0;
  for (std::int32_t i = 0; i < n_walls; ++i) {
    const std::int32_t w = positions[i];
    p.layout.walls.push_back(along(w, w + 2, 0, span));
    const bool closes = walled_off && i == goal_wall;
    const std::int32_t doors = closes ? 1 : d.between(1, 2);
    for (std::int32_t k = 0; k < doors; ++k) {
      // Door k of n sits in the k-th n-th of the wall, away from the outer walls.
      const std::int32_t lo = 2 + k * (span - 4) / doors, hi = 2 + (k + 1) * (span - 4) / doors;
      const std::int32_t door = closes ? 10 : d.between(10, 15);
      const std::int32_t at = d.between(lo, hi - door);
      p.layout.openings.push_back(along(w, w + 2, at, at + door));
      if (closes) p.closing = doorway_closer(!walls_vertical, w, at, door);
    }
  }
  const std::int32_t first_end = positions[0], last_begin = positions[n_walls - 1] + 2;
  const Region before = walls_vertical ? Region{1, 1, first_end, span - 1} : Region{1, 1, span - 1, first_end};
  const Region after =
      walls_vertical ? Region{last_begin, 1, length - 1, span - 1} : Region{1, last_begin, span - 1, length - 1};
  p.start_region = start_first ? before : after;
  p.goal_region = start_first ? after : before;
  p.walled_off = walled_off;
  return p;
}

// Rooms either side of an east-west corridor, one door each onto it.
Plan office_plan(Draw& d, bool walled_off) {
  Plan p;
  const std::int32_t rooms = d.between(3, 5), room_w = d.between(30, 50);
  const std::int32_t depth = d.between(30, 45), corridor = d.between(16, 22);
  const std::int32_t width = rooms * room_w + 2, height = 6 + 2 * depth + corridor;
  p.layout.width_m = kCellM * static_cast<float>(width);
  p.layout.height_m = kCellM * static_cast<float>(height);
  const std::int32_t south_wall = 1 + depth, north_wall = 3 + depth + corridor;  // each 2 cells thick
  p.layout.walls.push_back(cells(0, south_wall, width, south_wall + 2));
  p.layout.walls.push_back(cells(0, north_wall, width, north_wall + 2));
  for (std::int32_t i = 1; i < rooms; ++i) {
    const std::int32_t x = 1 + i * room_w;
    p.layout.walls.push_back(cells(x - 1, 0, x + 1, south_wall));
    p.layout.walls.push_back(cells(x - 1, north_wall + 2, x + 1, height));
  }
  auto room_region = [&](std::int32_t side, std::int32_t i) {
    const std::int32_t x0 = 1 + i * room_w + (i > 0 ? 1 : 0), x1 = 1 + (i + 1) * room_w - (i + 1 < rooms ? 1 : 0);
    return side == 0 ? Region{x0, 1, x1, south_wall} : Region{x0, north_wall + 2, x1, height - 1};
  };
  const std::int32_t start_side = d.between(0, 1), start_room = d.between(0, rooms - 1);
  std::int32_t goal_side = d.between(0, 1), goal_room = d.between(0, rooms - 1);
  if (goal_side == start_side && goal_room == start_room) goal_room = (goal_room + 1 + d.between(0, rooms - 2)) % rooms;
  for (std::int32_t side = 0; side < 2; ++side) {
    for (std::int32_t i = 0; i < rooms; ++i) {
      const bool closes = walled_off && side == goal_side && i == goal_room;
      const std::int32_t door = closes ? 10 : d.between(10, 12);
      const std::int32_t at = 1 + i * room_w + d.between(3, room_w - 3 - door);
      const std::int32_t wall = side == 0 ? south_wall : north_wall;
      p.layout.openings.push_back(cells(at, wall, at + door, wall + 2));
      if (closes) p.closing = doorway_closer(true, wall, at, door);
    }
  }
  p.start_region = room_region(start_side, start_room);
  p.goal_region = room_region(goal_side, goal_room);
  p.walled_off = walled_off;
  return p;
}

bool box_is_free(const Truth& truth, const Box& b) {
  const CellRange r = cells_of(b, truth.frame);
  for (std::int32_t y = r.lo.y; y <= r.hi.y; ++y)
    for (std::int32_t x = r.lo.x; x <= r.hi.x; ++x)
      if (truth.view().at({x, y}) != core::cost::free_space) return false;
  return true;
}

/// A cell centre in `region` with clearance in `truth`, at least kMinSeparationM from `away`
/// (when given). Falls back to the region's middle if nothing fits (never seen in practice).
core::Vec2 draw_point(Draw& d, const Truth& truth, const Region& region, const core::Vec2* away) {
  for (int i = 0; i < kPointAttempts; ++i) {
    const core::Vec2 p = centre_of_cell(d.between(region.x0, region.x1 - 1), d.between(region.y0, region.y1 - 1));
    if (!truth.disc_free(p, kClearanceM)) continue;
    if (away != nullptr && (p - *away).norm() < kMinSeparationM) continue;
    return p;
  }
  return centre_of_cell((region.x0 + region.x1) / 2, (region.y0 + region.y1) / 2);
}

/// A box of 3-8 cells a side: half of them near the straight line start->goal, where the
/// robot will meet them, the rest anywhere.
Box draw_box(Draw& d, const core::Vec2& start, const core::Vec2& goal, std::int32_t width, std::int32_t height) {
  const std::int32_t sx = d.between(3, 8), sy = d.between(3, 8);
  std::int32_t cx = 0, cy = 0;
  if (d.one_in(2)) {
    const core::CellXY a = frame_10cm().cell_of(start), b = frame_10cm().cell_of(goal);
    const std::int32_t t = d.between(25, 75);
    cx = a.x + (b.x - a.x) * t / 100 + d.between(-10, 10);
    cy = a.y + (b.y - a.y) * t / 100 + d.between(-10, 10);
  } else {
    cx = d.between(1, width - 2);
    cy = d.between(1, height - 2);
  }
  return cells(cx - sx / 2, cy - sy / 2, cx - sx / 2 + sx, cy - sy / 2 + sy);
}


void add_boxes(Draw& d, Plan& p, Truth& truth, TruthPlanner& planner, std::int32_t width, std::int32_t height,
               const core::RobotBody& body, float start_box_clearance_m) {
  Layout& l = p.layout;
  const core::GridFrame frame = frame_10cm();
  // A start or goal may stand nearer a wall than kPassableRadiusM: the margin is asked for
  // everywhere else. Should the known layout itself not allow it, boxes only must not cut the way.
  auto keeps_margin = [&] {
    return planner.plan_with_margin(truth.view(), frame, l.start.position, l.goal, body.radius_m, kPassableRadiusM,
                                    kNearEndpointM).reachable;
  };
  const bool margin_possible = keeps_margin();
  const std::int32_t wanted = d.between(2, 6);
  for (int attempt = 0; attempt < kBoxAttempts && static_cast<std::int32_t>(l.unknown.size()) < wanted; ++attempt) {
    const Box b = draw_box(d, l.start.position, l.goal, width, height);
    if (!box_is_free(truth, b)) continue;
    paint(*truth.grid, frame, b, core::cost::lethal);
    const bool start_clear = start_box_clearance_m > 0.0F ? distance_to(b, l.start.position) >= start_box_clearance_m
                                                          : truth.disc_free(l.start.position, kClearanceM);
    const bool clear = start_clear && truth.disc_free(l.goal, kClearanceM);
    // Only a walled-off goal may be unreachable: elsewhere a box must not cut the way, nor
    // narrow it below what sonars can map as passable (a 2DX, 0.25 m radius, in a gap the
    // sonar cones cannot resolve is a coin toss, not a test): the way stays open for a disc
    // of kPassableRadiusM.
    const bool keeps_way = p.walled_off || (margin_possible ? keeps_margin()
                                                            : planner.plan(truth.view(), frame, l.start.position, l.goal,
                                                                           body.radius_m).reachable);
    if (clear && keeps_way) {
      l.unknown.push_back(b);
    } else {
      paint(*truth.grid, frame, b, core::cost::free_space);
    }
  }
}

}  // namespace fastnav::scenarios::detail
