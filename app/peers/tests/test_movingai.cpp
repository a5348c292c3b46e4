// Moving AI's arena map (49x49): Boost, textbook and fastnav agree on every sampled query,
// and match the published optimal length within 1e-5 relative.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fastnav/core/planner.hpp"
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

// Four header lines (type, height, width, map), then the rows: '.', 'G', 'S' free, all else lethal.
void load_map(const std::string& file) {
  std::ifstream in(file);
  REQUIRE(in);
  std::string line, key;
  std::int32_t height = 0, width = 0;
  for (int i = 0; i < 4 && std::getline(in, line); ++i) {
    std::istringstream fields(line);
    fields >> key;
    if (key == "height") fields >> height;
    if (key == "width") fields >> width;
  }
  REQUIRE(arena.resize(width, height) == GridStatus::ok);
  for (std::int32_t y = 0; y < height; ++y) {
    REQUIRE(std::getline(in, line));
    for (std::int32_t x = 0; x < width; ++x) {
      const char ch = line[static_cast<std::size_t>(x)];
      arena.set({x, y}, ch == '.' || ch == 'G' || ch == 'S' ? cost::free_space : cost::lethal);
    }
  }
}

struct Query {
  CellXY start;
  CellXY goal;
  double optimal = 0;
};

// A version line, then: bucket, map, width, height, start x, y, goal x, y, optimal length.
std::vector<Query> load_scen(const std::string& file) {
  std::ifstream in(file);
  REQUIRE(in);
  std::string line, map_name;
  std::getline(in, line);
  std::vector<Query> queries;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    int bucket = 0, w = 0, h = 0;
    Query q;
    fields >> bucket >> map_name >> w >> h >> q.start.x >> q.start.y >> q.goal.x >> q.goal.y >> q.optimal;
    if (fields) queries.push_back(q);
  }
  return queries;
}
}  // namespace

TEST_CASE("movingai: arena, Boost and textbook agree with fastnav and the published optimum") {
  load_map(kDir + "arena.map");
  const std::vector<Query> all = load_scen(kDir + "arena.map.scen");
  REQUIRE(all.size() == 160);
  BoostAStar boost_astar(arena.view());
  TextbookAStar textbook(arena.view());
  int checked = 0;
  // Every 8th query: 20 spread over all buckets, from 1 to about 50 cells long.
  for (std::size_t i = 0; i < all.size(); i += 8) {
    const Query& q = all[i];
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
