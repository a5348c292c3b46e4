#pragma once
// Internal: a scenario described as boxes, and its assembly into grids plus the truth check.
#include <memory>
#include <string>
#include <vector>

#include "fastnav/core/disc_contact.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "fastnav/scenarios/truth.hpp"

namespace fastnav::scenarios::detail {

inline constexpr float kCellM = 0.1F;  // every built-in scenario uses 10 cm cells

struct Layout {
  std::string name;
  float width_m = 0.0F, height_m = 0.0F;  // a closed room this size: the outer ring of cells is wall
  std::vector<Box> walls;                 // known walls
  std::vector<Box> openings;              // carved free after the walls: doorways, corridors
  std::vector<Box> unknown;               // in the truth only
  core::Pose2 start;
  core::Vec2 goal = core::Vec2::Zero();
};

inline core::GridFrame frame_10cm() noexcept { return core::GridFrame{kCellM, core::Vec2::Zero()}; }

/// The outer ring, then the walls, then the openings. O(cells).
std::unique_ptr<KnownMap> draw_known(const Layout& layout, const core::GridFrame& frame);

/// The truth while a scenario is drawn: its grid and frame.
struct Truth {
  std::unique_ptr<MapGrid> grid;
  core::GridFrame frame;
  core::GridView view() const noexcept { return grid->view(); }
  /// No lethal cell (nor the outside) within `radius_m` of `p` (core::disc_free). O((r / res)^2).
  bool disc_free(const core::Vec2& p, float radius_m) const noexcept { return core::disc_free(view(), frame, p, radius_m); }
};

/// A copy of `known` with `boxes` painted lethal. O(cells).
Truth truth_of(const KnownMap& known, const std::vector<Box>& boxes, const core::GridFrame& frame);

/// Grids and the truth check for a layout, for a robot of `body`.
Scenario assemble(Layout layout, TruthPlanner& planner, const core::RobotBody& body);

}  // namespace fastnav::scenarios::detail
