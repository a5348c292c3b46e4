#pragma once
// Internal: the pieces the generated scenarios share: a seeded draw of whole cells, the room and
// office layouts with the regions where a start and a goal may stand, and the boxes.
#include <cstdint>

#include "fastnav/core/random.hpp"
#include "layout.hpp"

namespace fastnav::scenarios::detail {

inline constexpr float kClearanceM = 0.35F;
inline constexpr float kPassableRadiusM = 0.40F;  // gaps boxes leave on a reachable way: 0.8 m at least
inline constexpr float kNearEndpointM = 0.5F;    // where a start or goal near a wall relaxes that margin
inline constexpr float kMinSeparationM = 3.0F;
inline constexpr int kBoxAttempts = 400;
inline constexpr int kPointAttempts = 2000;

struct Draw {
  core::Random rng;
  /// Uniform integer in [lo, hi] (the modulo bias is below 1e-7 for these small ranges).
  std::int32_t between(std::int32_t lo, std::int32_t hi) {
    return lo + static_cast<std::int32_t>(rng.next() % static_cast<std::uint32_t>(hi - lo + 1));
  }
  bool one_in(std::int32_t n) { return between(1, n) == 1; }
};

/// A box covering cells [x0, x1) x [y0, y1).
Box cells(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1);

/// A region of cells [x0, x1) x [y0, y1) where the start or the goal may be drawn.
struct Region {
  std::int32_t x0, y0, x1, y1;
};

/// What a generator lays out before boxes: the known layout, where start and goal may go,
/// and, when the goal is to be walled off, the box that closes its doorway.
struct Plan {
  Layout layout;
  Region start_region{}, goal_region{};
  bool walled_off = false;
  Box closing{};
};

/// A room 6-12 m a side, split across its longer side by one or two walls with doorways; the
/// start on one side of all walls, the goal on the other.
Plan room_plan(Draw& d, bool walled_off);
/// Rooms either side of an east-west corridor, one door each onto it; start and goal in
/// different rooms.
Plan office_plan(Draw& d, bool walled_off);

/// Whether every cell under `b` is free in `truth`.
bool box_is_free(const Truth& truth, const Box& b);

/// A cell centre in `region` with clearance in `truth`, at least kMinSeparationM from `away`
/// (when given). Falls back to the region's middle if nothing fits (never seen in practice).
core::Vec2 draw_point(Draw& d, const Truth& truth, const Region& region, const core::Vec2* away);

/// A box of 3-8 cells a side: half of them near the straight line start->goal, where the
/// robot will meet them, the rest anywhere.
Box draw_box(Draw& d, const core::Vec2& start, const core::Vec2& goal, std::int32_t width, std::int32_t height);

/// Draws up to 2-6 unknown boxes into `l.unknown` (painting them into `truth`) that keep the
/// start and goal clear and, unless the goal is walled off, keep the way open for a disc of
/// kPassableRadiusM except within kNearEndpointM of the start and goal, where the robot's
/// own (`body`'s radius) is enough. Clear: kClearanceM of
/// free truth round both; with `start_box_clearance_m` > 0 the start (which may stand by a
/// wall) only needs each box that far away.
void add_boxes(Draw& d, Plan& p, Truth& truth, TruthPlanner& planner, std::int32_t width, std::int32_t height,
               const core::RobotBody& body, float start_box_clearance_m = 0.0F);

}  // namespace fastnav::scenarios::detail
