// Moving AI's arena map (49x49): Boost, textbook and fastnav agree on every sampled query,
// and match the published optimal length within 1e-5 relative.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "fastnav/core/planner.hpp"
#include "fastnav/maps/movingai.hpp"
#include "fastnav/peers/boost_astar.hpp"
#include "fastnav/peers/textbook_astar.hpp"

using namespace fastnav::core;
using fastnav::peers::BoostAStar;
using fastnav::peers::PeerResult;
using fastnav::peers::TextbookAStar;

namespace {
Grid<64, 64> arena;
FastAStar<64, 64> fast;
PathBuffer<4096> buffer;

const std::string kDir = FASTNAV_PEERS_SHARED_DIR "/movingai/";

void load_map(const std::string& file) {
  const auto m = fastnav::maps::load_movingai_map(file);
  REQUIRE(m);
  REQUIRE(fastnav::maps::copy_to_grid(*m.value, arena) == GridStatus::ok);
}
}  // namespace

TEST_CASE("movingai: arena, Boost and textbook agree with fastnav and the published optimum") {
  load_map(kDir + "arena.map");
  const auto scen = fastnav::maps::load_movingai_scen(kDir + "arena.map.scen");
  REQUIRE(scen);
  const auto& all = scen.value->queries;
  REQUIRE(all.size() == 160);
  BoostAStar boost_astar(arena.view());
  TextbookAStar textbook(arena.view());
  int checked = 0;
  // Every 8th query: 20 spread over all buckets, from 1 to about 50 cells long.
  for (std::size_t i = 0; i < all.size(); i += 8) {
    const auto& q = all[i];
    INFO("query " << i << " (" << q.start.x << "," << q.start.y << ")->(" << q.goal.x << "," << q.goal.y
                  << ") optimal " << q.optimal);
    PathSpan path = buffer.span();
    const PlanResult ref = fast.plan(arena.view(), q.start, q.goal, PlanOptions{}, path);
    const PeerResult b = boost_astar.plan(q.start, q.goal);
    const PeerResult a = textbook.plan(q.start, q.goal, PlanOptions{});
    REQUIRE(ref.status == PlanStatus::found);
    REQUIRE(b.found);
    REQUIRE(a.found);
    CHECK(b.cost_units == ref.cost_units);
    CHECK(a.cost_units == ref.cost_units);
    CHECK(std::abs(b.cost - q.optimal) <= 1e-5 * q.optimal);
    ++checked;
  }
  CHECK(checked == 20);
}
