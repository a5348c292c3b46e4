// The costmap: known map + sensed obstacles + inflation, kept incrementally, checked against a
// from-scratch reference computed in the test.
#include <catch2/catch.hpp>

#include <vector>

#include "front_ring.hpp"
#include "fastnav/core/costmap.hpp"
#include "fastnav/core/planner.hpp"

using namespace fastnav::core;

namespace {
Grid<64, 64> known;
Grid<64, 64> world;  // the truth the sonars see
OccupancyGrid<64, 64> occupancy;
Costmap<64, 64> costmap;
CellList<8192> occ_changes, cost_changes;
const GridFrame frame{0.1F, Vec2::Zero()};
const CostmapParams params = CostmapParams::for_body(test::p2dx_body());  // inscribed 0.25 m, inflated 0.45 m, level 48

// The cost every cell should have, by brute force over every obstacle.
Cost expected(CellXY c) {
  auto obstacle = [](CellXY o) {
    return known.at(o) == cost::lethal || occupancy.state(o) == CellState::occupied;
  };
  if (obstacle(c)) return cost::lethal;
  float best = 1e9F;
  for (std::int32_t y = 0; y < known.height(); ++y)
    for (std::int32_t x = 0; x < known.width(); ++x)
      if (obstacle({x, y})) best = std::min(best, static_cast<float>((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y)));
  const Cost k = known.at(c);
  if (best <= 2.5F * 2.5F) return cost::inscribed;
  if (k == cost::unknown || k == cost::inscribed) return k;
  if (best <= 4.5F * 4.5F && k < 48) return 48;
  return k;
}
void check_all() {
  for (std::int32_t y = 0; y < known.height(); ++y)
    for (std::int32_t x = 0; x < known.width(); ++x) {
      INFO("cell " << x << "," << y);
      REQUIRE(costmap.at({x, y}) == expected({x, y}));
    }
}
}  // namespace

TEST_CASE("costmap: a known wall is lethal, inscribed within the radius, then a cost band") {
  REQUIRE(known.resize(30, 20) == GridStatus::ok);
  for (std::int32_t y = 0; y < 20; ++y) known.set({15, y}, cost::lethal);
  REQUIRE(occupancy.reset(30, 20));
  REQUIRE(costmap.reset(known.view(), frame, params) == CostmapStatus::ok);
  CHECK(costmap.at({15, 10}) == cost::lethal);
  CHECK(costmap.at({13, 10}) == cost::inscribed);  // 0.2 m from the wall's cell
  CHECK(costmap.at({12, 10}) == 48);               // 0.3 m
  CHECK(costmap.at({11, 10}) == 48);               // 0.4 m
  CHECK(costmap.at({10, 10}) == cost::free_space);  // 0.5 m
  CHECK(costmap.at({-1, 0}) == cost::lethal);
  check_all();
}

TEST_CASE("costmap: sensed obstacles come and go incrementally, exactly as a rebuild would have them") {
  REQUIRE(known.resize(50, 40) == GridStatus::ok);
  REQUIRE(world.resize(50, 40) == GridStatus::ok);
  for (std::int32_t x = 0; x < 50; ++x) {
    known.set({x, 0}, cost::lethal);
    known.set({x, 39}, cost::lethal);
  }
  known.set({5, 5}, 100);           // a grey tile stays grey unless the band is dearer
  known.set({40, 30}, cost::unknown);
  for (std::int32_t y = 15; y < 20; ++y)
    for (std::int32_t x = 20; x < 24; ++x) world.set({x, y}, cost::lethal);  // a box the map lacks
  for (std::int32_t x = 0; x < 50; ++x) {
    world.set({x, 0}, cost::lethal);
    world.set({x, 39}, cost::lethal);
  }
  REQUIRE(occupancy.reset(50, 40));
  REQUIRE(costmap.reset(known.view(), frame, params) == CostmapStatus::ok);
  Random rng(21);
  SonarParams sonar;
  for (int step = 0; step < 120; ++step) {
    if (step == 60) {  // the box is taken away: it must clear from the costmap too
      for (std::int32_t y = 15; y < 20; ++y)
        for (std::int32_t x = 20; x < 24; ++x) world.set({x, y}, cost::free_space);
    }
    const Pose2 robot{Vec2{0.8F + 1.5F * rng.uniform(), 1.0F + 2.0F * rng.uniform()}, -0.6F + 1.2F * rng.uniform()};
    CellSpan occ = occ_changes.span();
    for (const SonarMount& m : test::front_ring()) {
      const Pose2 sensor = compose(robot, m.pose());
      occupancy.integrate(frame, sensor, simulate_sonar(world.view(), frame, sensor, sonar, rng), sonar, occ);
    }
    REQUIRE_FALSE(occ.overflow);
    std::vector<Cost> before(50 * 40);
    for (std::int32_t y = 0; y < 40; ++y)
      for (std::int32_t x = 0; x < 50; ++x) before[static_cast<std::size_t>(y * 50 + x)] = costmap.at({x, y});
    CellSpan costs = cost_changes.span();
    costmap.update(occupancy, occ, costs);
    REQUIRE_FALSE(costs.overflow);
    std::vector<bool> listed(50 * 40, false);
    for (std::uint32_t i = 0; i < costs.size; ++i) listed[static_cast<std::size_t>(costs.data[i].y * 50 + costs.data[i].x)] = true;
    for (std::int32_t y = 0; y < 40; ++y)
      for (std::int32_t x = 0; x < 50; ++x) {
        const auto i = static_cast<std::size_t>(y * 50 + x);
        if (before[i] != costmap.at({x, y})) REQUIRE(listed[i]);  // every change is listed
      }
    // Only the inflation disks of the changed occupancy cells were touched.
    for (std::uint32_t i = 0; i < costs.size; ++i) {
      bool near_a_change = false;
      for (std::uint32_t k = 0; k < occ.size && !near_a_change; ++k) {
        const std::int32_t dx = costs.data[i].x - occ.data[k].x, dy = costs.data[i].y - occ.data[k].y;
        near_a_change = dx * dx + dy * dy <= 4 * 4 + 2 * 2;  // within 4.5 cells
      }
      REQUIRE(near_a_change);
    }
    if (step % 10 == 9) check_all();
  }
  check_all();
  // The box was seen, then cleared.
  bool box_seen_after_removal = false;
  for (std::int32_t y = 15; y < 20; ++y)
    for (std::int32_t x = 20; x < 24; ++x) box_seen_after_removal |= costmap.at({x, y}) == cost::lethal;
  CHECK_FALSE(box_seen_after_removal);
}

TEST_CASE("costmap: beams that graze a known wall never erase it") {
  REQUIRE(known.resize(40, 40) == GridStatus::ok);
  for (std::int32_t x = 0; x < 40; ++x) known.set({x, 20}, cost::lethal);
  REQUIRE(world.resize(40, 40) == GridStatus::ok);  // the world where the echoes go astray: no wall
  REQUIRE(occupancy.reset(40, 40));
  REQUIRE(costmap.reset(known.view(), frame, params) == CostmapStatus::ok);
  SonarParams sonar;
  // Sensors sliding along the wall at a shallow angle hear nothing (specular reflection):
  // max-range readings that sweep across the wall's cells.
  for (int i = 0; i < 200; ++i) {
    const Pose2 sensor{Vec2{0.2F + 0.01F * static_cast<float>(i), 1.95F}, deg_to_rad(8.0F)};
    CellSpan occ = occ_changes.span();
    occupancy.integrate(frame, sensor, SonarReading{sonar.max_range_m, false}, sonar, occ);
    CellSpan costs = cost_changes.span();
    costmap.update(occupancy, occ, costs);
  }
  std::size_t freed = 0;
  for (std::int32_t x = 0; x < 40; ++x) {
    freed += occupancy.state({x, 20}) == CellState::free_space;
    CHECK(costmap.at({x, 20}) == cost::lethal);
  }
  CHECK(freed > 5);  // the occupancy grid did see the wall's cells as free...
  check_all();       // ...and the costmap kept the known wall and its inflation
}

TEST_CASE("costmap: the planner plans on it and keeps the robot's radius off the walls") {
  REQUIRE(known.resize(40, 20) == GridStatus::ok);
  for (std::int32_t y = 0; y < 14; ++y) known.set({20, y}, cost::lethal);  // a wall with a gap below
  REQUIRE(costmap.reset(known.view(), frame, params) == CostmapStatus::ok);
  static FastAStar<64, 64> planner;
  static PathBuffer<4096> path_buffer;
  PathSpan path = path_buffer.span();
  const PlanResult r = planner.plan(costmap.view(), {5, 5}, {35, 5}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::found);
  for (std::uint32_t i = 0; i < path.size; ++i) {
    const Cost c = costmap.at(path.data[i]);
    CHECK(c != cost::inscribed);
    CHECK(c != cost::lethal);
    CHECK(path.data[i].y >= 0);
  }
  CHECK(costmap.reset(known.view(), GridFrame{0.0F, Vec2::Zero()}, params) == CostmapStatus::bad_params);
  static Grid<80, 80> big;
  REQUIRE(big.resize(70, 10) == GridStatus::ok);
  CHECK(costmap.reset(big.view(), frame, params) == CostmapStatus::too_large);
}
