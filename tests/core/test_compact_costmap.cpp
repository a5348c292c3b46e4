// CompactCostmap against Costmap: after every reset and every update, every cell's cost is the
// same; the flip counts are the same; every cell whose cost changed is in the compact one's
// change list.
// Random known maps with walls, cost levels, unknown and inscribed cells; several radii and
// resolutions; random sonar episodes against a truth with boxes that come and go; bumper marks
// and forgotten discs; change lists that overflow; and the same statuses for bad arguments.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "front_ring.hpp"
#include "fastnav/core/compact_costmap.hpp"
#include "fastnav/core/costmap.hpp"
#include "fastnav/core/sonar.hpp"
#include "fastnav_test/test_rng.hpp"

using namespace fastnav::core;
using fastnav::test::Rng;

namespace {

constexpr std::int32_t kMax = 56;
Grid<kMax, kMax> known;
Grid<kMax, kMax> world;
Grid<kMax + 1, kMax> too_wide;
OccupancyGrid<kMax, kMax> occupancy;
Costmap<kMax, kMax> reference;
CompactCostmap<kMax, kMax> compact;
CellList<4096> occ_changes, ref_changes, compact_changes;
CellList<6> small_occ_changes;  // overflows on most sweeps: the whole map is re-read

void require_same_costs() {
  REQUIRE(compact.width() == reference.width());
  REQUIRE(compact.height() == reference.height());
  for (std::int32_t y = -1; y <= reference.height(); ++y)
    for (std::int32_t x = -1; x <= reference.width(); ++x) {
      INFO("cell " << x << "," << y);
      REQUIRE(int{compact.at({x, y})} == int{reference.at({x, y})});
    }
  // The padded planning grids, border included, are byte for byte the same.
  const GridView a = reference.view(), b = compact.view();
  for (std::size_t i = 0; i < a.padded_cells(); ++i) REQUIRE(int{a.cells[i]} == int{b.cells[i]});
}

void random_known(Rng& rng, std::int32_t w, std::int32_t h) {
  REQUIRE(known.resize(w, h) == GridStatus::ok);
  const std::uint32_t walls = rng.below(12), levels = rng.below(20);
  for (std::int32_t y = 0; y < h; ++y)
    for (std::int32_t x = 0; x < w; ++x) {
      const std::uint32_t r = rng.below(100);
      if (r < walls) known.set({x, y}, cost::lethal);
      else if (r < walls + levels) known.set({x, y}, static_cast<Cost>(rng.range(1, cost::max_level)));
      else if (r < walls + levels + 2) known.set({x, y}, cost::unknown);
      else if (r < walls + levels + 3) known.set({x, y}, cost::inscribed);
    }
}

// One update of both with the same occupancy changes; checks costs, flips and change lists.
void update_both(const CellSpan& occ) {
  std::vector<Cost> before(static_cast<std::size_t>(known.width() * known.height()));
  for (std::int32_t y = 0; y < known.height(); ++y)
    for (std::int32_t x = 0; x < known.width(); ++x)
      before[static_cast<std::size_t>(y * known.width() + x)] = reference.at({x, y});
  CellSpan rc = ref_changes.span(), cc = compact_changes.span();
  const std::uint32_t ref_flips = reference.update(occupancy, occ, rc);
  const std::uint32_t compact_flips = compact.update(occupancy, occ, cc);
  REQUIRE(compact_flips == ref_flips);
  REQUIRE_FALSE(cc.overflow);
  require_same_costs();
  std::vector<bool> listed(before.size(), false);
  for (std::uint32_t i = 0; i < cc.size; ++i) listed[static_cast<std::size_t>(cc.data[i].y * known.width() + cc.data[i].x)] = true;
  for (std::int32_t y = 0; y < known.height(); ++y)
    for (std::int32_t x = 0; x < known.width(); ++x) {
      const auto i = static_cast<std::size_t>(y * known.width() + x);
      INFO("cell " << x << "," << y);
      if (before[i] != compact.at({x, y})) REQUIRE(listed[i]);
    }
}

}  // namespace

TEST_CASE("compact costmap: the same costs as Costmap after reset, on random maps and parameters", "[compact]") {
  Rng rng{314};
  const std::array<CostmapParams, 5> params{{
      CostmapParams::for_body(test::p2dx_body()),  // the Pioneer: 0.25 m inscribed, 0.45 m band
      CostmapParams{0.0F, 0.0F, 48},   // no inflation
      CostmapParams{0.25F, 0.25F, 10}, // no band
      CostmapParams{0.1F, 1.0F, 200},  // a wide, dear band
      CostmapParams{0.33F, 0.61F, 1},  // radii off the cell grid
  }};
  for (int map = 0; map < 40; ++map) {
    random_known(rng, rng.range(1, kMax), rng.range(1, kMax));
    const GridFrame frame{rng.chance(50) ? 0.1F : 0.05F + 0.1F * static_cast<float>(rng.below(3)), Vec2{0.3F, -1.0F}};
    const CostmapParams& p = params[static_cast<std::size_t>(map) % params.size()];
    INFO("map " << map << " resolution " << frame.resolution_m);
    REQUIRE(reference.reset(known.view(), frame, p) == CostmapStatus::ok);
    REQUIRE(compact.reset(known.view(), frame, p) == CostmapStatus::ok);
    require_same_costs();
  }
}

TEST_CASE("compact costmap: the same statuses as Costmap for bad arguments", "[compact]") {
  REQUIRE(known.resize(10, 10) == GridStatus::ok);
  REQUIRE(too_wide.resize(kMax + 1, 3) == GridStatus::ok);
  const GridFrame frame{};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    GridView map;
    GridFrame frame;
    CostmapParams params;
    CostmapStatus want;
  };
  const std::array<Case, 9> cases{{
      {GridView{}, frame, {}, CostmapStatus::empty},
      {GridView{known.view().cells, 0, 4}, frame, {}, CostmapStatus::empty},
      {too_wide.view(), frame, {}, CostmapStatus::too_large},
      {known.view(), GridFrame{0.0F, Vec2::Zero()}, {}, CostmapStatus::bad_params},
      {known.view(), frame, {-0.1F, 0.45F, 48}, CostmapStatus::bad_params},
      {known.view(), frame, {0.5F, 0.45F, 48}, CostmapStatus::bad_params},
      {known.view(), frame, {0.25F, nan, 48}, CostmapStatus::bad_params},
      {known.view(), frame, {0.25F, 10.1F, 48}, CostmapStatus::bad_params},
      {known.view(), frame, {0.25F, 0.45F, cost::inscribed}, CostmapStatus::bad_params},
  }};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO("case " << i);
    CHECK(reference.reset(cases[i].map, cases[i].frame, cases[i].params) == cases[i].want);
    CHECK(compact.reset(cases[i].map, cases[i].frame, cases[i].params) == cases[i].want);
  }
  // A failed reset keeps the previous map: both still answer as before.
  REQUIRE(reference.reset(known.view(), frame, {}) == CostmapStatus::ok);
  REQUIRE(compact.reset(known.view(), frame, {}) == CostmapStatus::ok);
  CHECK(reference.reset(too_wide.view(), frame, {}) == CostmapStatus::too_large);
  CHECK(compact.reset(too_wide.view(), frame, {}) == CostmapStatus::too_large);
  require_same_costs();
  // An occupancy grid of another size changes nothing in either.
  REQUIRE(occupancy.reset(11, 10));
  CellSpan occ = occ_changes.span(), rc = ref_changes.span(), cc = compact_changes.span();
  occ.push({1, 1});
  CHECK(reference.update(occupancy, occ, rc) == 0);
  CHECK(compact.update(occupancy, occ, cc) == 0);
  CHECK(cc.size == 0);
}

TEST_CASE("compact costmap: sonar episodes, bumper marks and forgotten discs, update by update", "[compact]") {
  Rng rng{2718};
  const GridFrame frame{0.1F, Vec2::Zero()};
  SonarParams sonar;
  fastnav::core::Random noise(9);
  for (int episode = 0; episode < 4; ++episode) {
    const std::int32_t w = rng.range(20, kMax), h = rng.range(20, kMax);
    random_known(rng, w, h);
    REQUIRE(world.resize(w, h) == GridStatus::ok);
    for (std::int32_t y = 0; y < h; ++y)
      for (std::int32_t x = 0; x < w; ++x) world.set({x, y}, known.at({x, y}) == cost::lethal ? cost::lethal : cost::free_space);
    auto boxes = [&](Cost value, std::uint64_t seed) {  // the same boxes for the same seed
      Rng b{seed};
      for (int n = 0; n < 4; ++n) {
        const std::int32_t x0 = b.range(0, w - 4), y0 = b.range(0, h - 4);
        for (std::int32_t y = y0; y < y0 + 4; ++y)
          for (std::int32_t x = x0; x < x0 + 4; ++x) world.set({x, y}, value);
      }
    };
    const std::uint64_t box_seed = rng.next();
    boxes(cost::lethal, box_seed);
    REQUIRE(occupancy.reset(w, h));
    const CostmapParams p = CostmapParams::for_body(test::p2dx_body());
    REQUIRE(reference.reset(known.view(), frame, p) == CostmapStatus::ok);
    REQUIRE(compact.reset(known.view(), frame, p) == CostmapStatus::ok);
    for (int step = 0; step < 40; ++step) {
      if (step == 25) boxes(cost::free_space, box_seed);  // the boxes go: they must clear in both
      INFO("episode " << episode << " step " << step);
      const Pose2 robot{Vec2{0.1F * static_cast<float>(w) * noise.uniform(), 0.1F * static_cast<float>(h) * noise.uniform()},
                        6.2831853F * noise.uniform()};
      const bool small = step % 4 == 3;  // an overflowing change list now and then
      CellSpan occ = small ? small_occ_changes.span() : occ_changes.span();
      for (const SonarMount& m : test::front_ring()) {
        const Pose2 sensor = compose(robot, m.pose());
        occupancy.integrate(frame, sensor, simulate_sonar(world.view(), frame, sensor, sonar, noise), sonar, occ);
      }
      if (step % 7 == 2) occupancy.mark_occupied(frame.cell_of(robot.position), occ);
      if (step % 9 == 4) occupancy.forget_disc(frame, robot.position, 0.6F, occ);
      if (!small) REQUIRE_FALSE(occ.overflow);
      update_both(occ);
    }
  }
}
