#pragma once
// The Cortex-M image's scenario, in portable code: plan across the paper room on the known
// map with the fast A*, then walk the path; at every step a sweep of the Pioneer 2DX's eight
// front sonars is simulated against the truth (which holds O1 and O2), integrated into the
// occupancy grid and folded into the costmap, and when a cell of the remaining path is no
// longer traversable the planner replans from where the robot is. The robot is moved from
// cell to cell of its path (no kinematics: that is the host simulator's business), so every
// number the scenario reports is an integer that the same code gives on any target.
//
// It is a template over the planner and the costmap, so the host can run it with the core's
// original FastAStar and Costmap and the image with CompactFastAStar and CompactCostmap, and
// both must report the same numbers (expected.hpp). Allocates nothing.
#include <cstdint>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/core/random.hpp"
#include "fastnav/core/sonar.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "paper_room.hpp"

namespace fastnav::cortex_m {

inline constexpr std::uint64_t kSonarSeed = 2024;    // the simulated sonars' noise
inline constexpr std::uint32_t kMaxSweeps = 400;     // far more than the walk needs
inline constexpr std::uint32_t kCellsPerSweep = 2;   // 0.2 m between sweeps
inline constexpr std::size_t kFrontSonars = 8;       // the 2DX's front ring, numbers 0..7

struct ScenarioReport {
  core::PlanResult first_plan;       ///< on the known map, before any sonar reading
  core::PlanResult last_plan;        ///< the last plan made (the first if nothing blocked it)
  core::PlanStatus failed = core::PlanStatus::found;  ///< the status of a plan that failed, if one did
  bool arrived = false;              ///< the walk reached the goal cell
  std::uint32_t replans = 0;
  std::uint32_t sweeps = 0;
  std::uint32_t cells_walked = 0;    ///< path cells stepped through, start excluded
  std::uint32_t walked_cost_units = 0;  ///< the cost of the walk on the known map's step costs
  std::uint32_t truth_collisions = 0;   ///< walked cells that are an obstacle in the truth
  std::uint32_t occupied_cells = 0;  ///< occupancy cells occupied at the end
  std::uint32_t box_cells_lethal = 0;   ///< cells of O1 and O2 that the costmap holds lethal at the end
  std::uint32_t costmap_hash = 0;    ///< FNV-1a of the padded planning grid at the end
  std::uint32_t occupancy_hash = 0;  ///< FNV-1a of the occupancy log-odds at the end
};

namespace detail {

constexpr std::uint32_t fnv1a(std::uint32_t h, std::uint8_t byte) noexcept { return (h ^ byte) * 16777619U; }

// The heading of a step to a neighbour, from a table (no trigonometry needed to face it).
inline float step_heading(core::CellXY from, core::CellXY to) noexcept {
  constexpr float kHeadings[3][3] = {
      {core::deg_to_rad(-135.0F), core::deg_to_rad(-90.0F), core::deg_to_rad(-45.0F)},  // dy = -1
      {core::deg_to_rad(180.0F), 0.0F, 0.0F},                                           // dy = 0
      {core::deg_to_rad(135.0F), core::deg_to_rad(90.0F), core::deg_to_rad(45.0F)},     // dy = +1
  };
  const std::int32_t dx = to.x - from.x, dy = to.y - from.y;
  return kHeadings[dy + 1][dx + 1];
}

inline bool traversable(core::Cost c) noexcept {
  return core::step::enter_cost(core::step::straight, c) != core::step::blocked;
}

}  // namespace detail

/// Runs the scenario. `path`, `occupancy_changes` and `cost_changes` are caller-owned lists
/// (the change lists may be short: an overflowed list makes the costmap re-read the map).
/// O(sweeps x (8 sonar cones + costmap updates) + replans x search). Allocates nothing.
template <class Planner, class Costmap>
ScenarioReport run_paper_room(Planner& planner, Costmap& costmap, core::OccupancyGridBase& occupancy, core::PathSpan path,
                              core::CellSpan occupancy_changes, core::CellSpan cost_changes) noexcept {
  ScenarioReport r;
  const core::GridFrame frame{kCellM, core::Vec2::Zero()};
  const core::GridView known = view_of(kKnownRoom);
  const core::GridView truth = view_of(kTruthRoom);
  const core::SonarParams sonar{};
  // 8-connected, w = 1, unknown cells lethal, and the Euclidean heuristic: its optimal paths
  // keep nearer the straight line R -> D than octile's (which runs the diagonal first and
  // passes both boxes), so the walk meets what the map lacks.
  core::PlanOptions options{};
  options.heuristic = core::Heuristic::euclidean;
  core::Random rng(kSonarSeed);
  if (costmap.reset(known, frame, core::CostmapParams::for_body(pioneer::pioneer_2dx().robot.body)) != core::CostmapStatus::ok ||
      !occupancy.reset(kRoomWidth, kRoomHeight)) {
    r.failed = core::PlanStatus::map_too_large;
    return r;
  }

  r.first_plan = planner.plan(costmap.view(), kStartCell, kGoalCell, options, path);
  r.last_plan = r.first_plan;
  if (r.first_plan.status != core::PlanStatus::found) {
    r.failed = r.first_plan.status;
    return r;
  }
  std::uint32_t at = 0;  // the robot's index on the path
  float heading = kStartHeadingRad;
  while (r.sweeps < kMaxSweeps) {
    const core::CellXY here = path.data[at];
    if (at + 1 < path.size) heading = detail::step_heading(here, path.data[at + 1]);
    const core::Pose2 robot{frame.center_of(here), heading};
    occupancy_changes.clear();
    for (const core::SonarMount& mount : pioneer::pioneer_2dx().robot.sonars.mounts().first(kFrontSonars)) {
      const core::Pose2 sensor = core::compose(robot, mount.pose());
      occupancy.integrate(frame, sensor, core::simulate_sonar(truth, frame, sensor, sonar, rng), sonar, occupancy_changes);
    }
    cost_changes.clear();
    costmap.update(occupancy, occupancy_changes, cost_changes);
    ++r.sweeps;

    bool blocked = false;
    for (std::uint32_t i = at + 1; i < path.size && !blocked; ++i) blocked = !detail::traversable(costmap.at(path.data[i]));
    if (blocked) {
      r.last_plan = planner.plan(costmap.view(), here, kGoalCell, options, path);
      ++r.replans;
      if (r.last_plan.status != core::PlanStatus::found) {
        r.failed = r.last_plan.status;
        break;
      }
      at = 0;
    }
    // Walk on along the path, adding up what the steps cost on the known map.
    for (std::uint32_t n = 0; n < kCellsPerSweep && at + 1 < path.size; ++n, ++at) {
      const core::CellXY a = path.data[at], b = path.data[at + 1];
      const bool diagonal = a.x != b.x && a.y != b.y;
      r.walked_cost_units += core::step::enter_cost(diagonal ? core::step::diagonal : core::step::straight, known.at(b));
      if (truth.at(b) == core::cost::lethal) ++r.truth_collisions;
      ++r.cells_walked;
    }
    if (at + 1 >= path.size) {
      r.arrived = path.data[at] == kGoalCell;
      break;
    }
  }

  std::uint32_t h = 2166136261U;
  const core::GridView v = costmap.view();
  for (std::size_t i = 0; i < v.padded_cells(); ++i) h = detail::fnv1a(h, v.cells[i]);
  r.costmap_hash = h;
  h = 2166136261U;
  for (std::int32_t y = 0; y < kRoomHeight; ++y) {
    for (std::int32_t x = 0; x < kRoomWidth; ++x) {
      h = detail::fnv1a(h, static_cast<std::uint8_t>(occupancy.log_odds({x, y})));
      if (occupancy.state({x, y}) == core::CellState::occupied) ++r.occupied_cells;
      if ((kO1.contains({x, y}) || kO2.contains({x, y})) && costmap.at({x, y}) == core::cost::lethal) ++r.box_cells_lethal;
    }
  }
  r.occupancy_hash = h;
  return r;
}

}  // namespace fastnav::cortex_m
