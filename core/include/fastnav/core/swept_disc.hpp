#pragma once
// A collision monitor on the cost grid: how far the robot's disc can travel along a motion
// command before it would touch a lethal cell, and the speed that still stops in that room.
// The sonars see only the front and only now; the grid remembers every obstacle sensed or
// known, so this catches what a front box cannot: a corner the robot's arc swings into, an
// obstacle beside it, the ground behind it when backing up.
// Pure functions over a GridView; O(samples x window cells); nothing allocates.
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/robot.hpp"

namespace fastnav::core {

struct SweptDiscParams {
  /// The disc of `body` (its radius), with the other fields at their defaults. O(1).
  static SweptDiscParams for_body(const RobotBody& body) noexcept {
    SweptDiscParams p;
    p.robot_radius_m = body.radius_m;
    return p;
  }
  float robot_radius_m = 0.0F;   ///< the robot's (RobotBody::radius_m): no robot has a default
  float margin_m = 0.03F;        ///< kept between the disc and a lethal cell
  float max_length_m = 1.0F;     ///< how far ahead the motion is checked
  float step_m = 0.02F;          ///< sample spacing along the motion
  float decel_mps2 = 0.3F;       ///< the base's braking (Pioneer 2DX: 300 mm/s^2)
  float latency_s = 0.2F;        ///< command to wheels: one control cycle plus the link
};

/// Distance from `p` to the nearest lethal cell's square (cells are squares of the frame's
/// resolution; out-of-map cells count as lethal), or `reach_m` when none lies within it.
/// O((reach / resolution)^2); allocates nothing.
float lethal_clearance(const GridView& grid, const GridFrame& frame, const Vec2& p, float reach_m) noexcept;

/// The length the disc can travel along the motion (v, w) held constant, forward when v > 0,
/// backward when v < 0, before its clearance falls below radius + margin. A motion that moves
/// away from (or along) a lethal cell the disc already overlaps is not stopped by it: only
/// getting closer counts. max_length_m when nothing is met, also when |v| is ~0 (turning in
/// place moves no part of a disc). O(max_length / step x window); allocates nothing.
float free_travel_m(const GridView& grid, const GridFrame& frame, const Pose2& pose, float v_mps, float w_radps,
                    const SweptDiscParams& params) noexcept;

/// free_travel_m among obstacle points instead of a grid's lethal cells: `points` in the robot's
/// frame (+x forward, +y left; the robot at the origin), e.g. this instant's sonar echoes, which
/// no pose error can shift. max_length_m when `points` is empty. O(max_length / step x
/// points); allocates nothing.
float free_travel_among_m(std::span<const Vec2> points, float v_mps, float w_radps, const SweptDiscParams& params) noexcept;

/// free_travel_m among the squares of `cells` alone (map frame `frame`, as the pose), not a
/// grid's lethal cells: cells some evidence says may hold an obstacle, say. max_length_m when
/// `cells` is empty. O(max_length / step x cells); allocates nothing.
float free_travel_among_cells_m(std::span<const CellXY> cells, const GridFrame& frame, const Pose2& pose, float v_mps,
                                float w_radps, const SweptDiscParams& params) noexcept;

/// The largest speed that stops within `free_m` after the latency: v * latency + v^2 / (2 decel)
/// <= free_m. 0 when free_m <= 0. O(1).
float stoppable_speed(float free_m, const SweptDiscParams& params) noexcept;

}  // namespace fastnav::core
