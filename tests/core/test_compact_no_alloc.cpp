// The compact planner and costmap allocate nothing: construction in place, every plan status,
// a reset and sonar-driven updates, all with heap counting on (alloc_counter.hpp; the counter's
// positive control is in test_no_alloc.cpp, in the same executable).
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <memory>

#include "alloc_counter.hpp"
#include "front_ring.hpp"
#include "fastnav/core/compact_costmap.hpp"
#include "fastnav/core/compact_planner.hpp"
#include "fastnav/core/sonar.hpp"

using namespace fastnav::core;
using fastnav::test::AllocCounts;
using fastnav::test::start_counting;
using fastnav::test::stop_counting;

TEST_CASE("no-alloc: the compact planner and costmap allocate nothing", "[alloc][compact]") {
  static Grid<60, 80> known;
  static Grid<60, 80> world;
  static OccupancyGrid<60, 80> occupancy;
  static CompactCostmap<60, 80> costmap;
  static CompactFastAStar<60, 80> planner;
  static CompactFastAStar<60, 80, 4> tiny_open;
  static PathBuffer<512> path_buffer;
  static CellList<512> occ_changes;
  static CellList<2048> cost_changes;
  static std::array<PlanStatus, 8> statuses{};
  (void)known.resize(60, 80);
  (void)world.resize(60, 80);
  for (std::int32_t x = 10; x < 50; ++x) known.set({x, 40}, cost::lethal);
  for (std::int32_t x = 20; x < 30; ++x) world.set({x, 20}, cost::lethal);
  const GridFrame frame{0.1F, Vec2::Zero()};
  const SonarParams sonar;
  Random rng(17);
  std::uint32_t flips = 0;
  std::destroy_at(&planner);

  start_counting();
  std::construct_at(&planner);
  const CostmapStatus reset = costmap.reset(known.view(), frame, CostmapParams::for_body(test::p2dx_body()));
  const bool occupancy_reset = occupancy.reset(60, 80);
  PathSpan path = path_buffer.span();
  PlanOptions o;
  statuses[0] = planner.plan(costmap.view(), {5, 5}, {55, 75}, o, path).status;
  for (int sweep = 0; sweep < 20; ++sweep) {
    const Pose2 robot{Vec2{2.5F, 1.0F}, 1.5F};
    CellSpan occ = occ_changes.span();
    for (const SonarMount& mount : test::front_ring()) {
      const Pose2 sensor = compose(robot, mount.pose());
      occupancy.integrate(frame, sensor, simulate_sonar(world.view(), frame, sensor, sonar, rng), sonar, occ);
    }
    CellSpan costs = cost_changes.span();
    flips += costmap.update(occupancy, occ, costs);
  }
  path = path_buffer.span();
  statuses[1] = planner.plan(costmap.view(), {5, 5}, {55, 75}, o, path).status;
  statuses[2] = planner.plan(costmap.view(), {5, 5}, {30, 40}, o, path).status;
  statuses[3] = tiny_open.plan(costmap.view(), {5, 5}, {55, 75}, o, path).status;
  o.max_expansions = 3;
  statuses[4] = planner.plan(costmap.view(), {5, 5}, {55, 75}, o, path).status;
  const AllocCounts counts = stop_counting();

  CHECK(counts.total() == 0);
  CHECK(reset == CostmapStatus::ok);
  CHECK(occupancy_reset);
  CHECK(flips > 0);
  CHECK(statuses[0] == PlanStatus::found);
  CHECK(statuses[1] == PlanStatus::found);
  CHECK(statuses[2] == PlanStatus::goal_blocked);
  CHECK(statuses[3] == PlanStatus::open_list_full);
  CHECK(statuses[4] == PlanStatus::budget_exhausted);
}
