#pragma once
// Scenarios for the navigation controller: what it is told (the known map, start, goal) and
// what is really there (the world: the known map plus obstacles the map lacks). Each is built
// for the body of the robot that will drive it (the simulated model's): its radius decides
// where a start may stand, which gaps boxes must leave and whether the goal is reachable.
// Host code: grids live on the heap and builders allocate.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/scenarios/box.hpp"

namespace fastnav::scenarios {

/// The controller's map: lethal walls and free cells, up to kMaxMapSide a side (~1 MB).
using KnownMap = MapGrid;

struct Scenario {
  std::string name;
  std::unique_ptr<KnownMap> known;           ///< the map the controller is given; never null once built
  /// The ground truth: known walls plus the unknown obstacles; never null once built. What a
  /// simulator is given as its world (the composition root converts it).
  std::unique_ptr<MapGrid> world;
  core::GridFrame frame;                     ///< shared by both grids: 10 cm cells, origin (0, 0)
  core::Pose2 start;                         ///< metres, heading in radians
  core::Vec2 goal = core::Vec2::Zero();      ///< metres
  std::vector<Box> unknown_obstacles;        ///< in `world`, not in `known`
  /// The robot's disc (its body's radius) can go from start to goal in the truth (computed
  /// with TruthPlanner, never assumed).
  bool goal_reachable_in_truth = false;
  /// The shortest such path (octile, on the inflated truth) in metres; 0 when unreachable.
  double truth_path_length_m = 0.0;
};

/// The paper's online experiment (Table 3): a 6 m x 8 m room (60 x 80 cells), start R = (1, 1)
/// facing +y, goal D = (5, 7). `obstacles` unknown boxes: 0 none, 1 O1 = [2.2, 2.8] x [3.0, 3.6],
/// 2 O1 and O2 = [3.3, 3.9] x [4.6, 5.2]; values outside 0..2 are clamped. The line R->D
/// crosses O1, then O2.
Scenario paper_room(int obstacles, const core::RobotBody& body);

/// A 16 m x 10 m office of two rooms: a dividing wall at x = 8 m with two 1.2 m doorways,
/// four unknown boxes; start (1.2, 1.2) facing +x, goal (14.5, 8.8).
Scenario two_room_office(const core::RobotBody& body);

/// A generated scenario, the same for the same seed on every platform (core::Random, i.e.
/// xoshiro128** seeded by splitmix64, drives everything; geometry is drawn in whole cells).
/// Odd seeds give a room (6-12 m a side, one or two dividing walls with doorways of 1.0-1.5 m),
/// even seeds an office (rooms either side of a corridor, a 1.0-1.2 m door each). 2-6 unknown
/// boxes of 0.3-0.8 m a side, half of them near the line start->goal; start and goal at cell
/// centres in free space, at least 3 m apart, with 0.35 m of clearance in the truth, on either
/// side of the walls (rooms) or in different rooms (offices); the start heading is a whole
/// number of degrees. Seeds divisible by 5 try to wall the goal off: its room's only
/// doorway is closed by a box; the other seeds keep it reachable (a box that would cut the
/// way is drawn again). `goal_reachable_in_truth` is computed either way.
Scenario random_scenario(std::uint64_t seed, const core::RobotBody& body);

/// A generated scenario that starts where robots start: the room or office of the same kind as
/// random_scenario's (odd seeds rooms, even seeds offices, every fifth goal walled off), but
/// the robot stands 0.05-0.30 m from a solid wall of its start region and faces it (within
/// 5 degrees). By seed / 2 mod 4: against a plain wall; in a pocket of known walls 0.10-0.25 m
/// either side of it, 0.6-1.0 m deep, open behind (a dock); in the same pocket made of
/// walls the map lacks; with an unknown 0.3-0.5 m box 0.05-0.15 m beside it. The other boxes
/// keep 0.75 m from the start. Deterministic for a seed, as random_scenario.
Scenario docked_scenario(std::uint64_t seed, const core::RobotBody& body);

/// A 100 m x 100 m office (1000 x 1000 cells): five east-west and three north-south corridors
/// 2 m wide, 5 m-wide rooms between them with 1.2 m doors, eight unknown boxes. Start in the
/// south-west corner room, goal in the north-east one. For timing the controller on a big map.
Scenario office_1000(const core::RobotBody& body);

/// The names make_scenario knows, in the order of `fastnav sim --help`.
const std::vector<std::string>& scenario_names();

struct ScenarioOrError {
  std::optional<Scenario> scenario;  ///< set on success
  std::string error;                 ///< empty on success
  bool ok() const noexcept { return scenario.has_value(); }
};

/// "paper-room" (uses `obstacles`, 0..2), "random" (uses `seed`), "office-1000",
/// "two-room-office"; parameters a scenario does not use are ignored. An unknown name or an
/// obstacle count outside 0..2 is an error.
ScenarioOrError make_scenario(std::string_view name, int obstacles, std::uint64_t seed, const core::RobotBody& body);

}  // namespace fastnav::scenarios
