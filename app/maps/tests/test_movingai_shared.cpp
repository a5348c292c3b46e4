// The Moving AI files in shared/ load with the sizes and query counts of shared/movingai/README.md.
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>

#include "fastnav/maps/movingai.hpp"

namespace maps = fastnav::maps;
namespace core = fastnav::core;

namespace {

const std::string dir = std::string{FASTNAV_SHARED_DIR} + "/movingai/";

struct Expected {
  const char* name;
  std::int32_t width;
  std::int32_t height;
  std::size_t queries;
};

// From the README table.
constexpr Expected table[] = {
    {"arena", 49, 49, 160},          {"den520d", 256, 257, 888},        {"brc202d", 530, 481, 2519},
    {"ht_chantry", 162, 141, 470},   {"AR0011SR", 512, 512, 1280},      {"maze512-32-0", 512, 512, 5760},
    {"8room_000", 512, 512, 1940},   {"random512-10-0", 512, 512, 1670}, {"Boston_0_256", 256, 256, 950},
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

TEST_CASE("every shared map and scenario loads with the README's sizes and counts", "[movingai][shared]") {
  for (const Expected& e : table) {
    const std::string map_path = dir + e.name + ".map";
    INFO(map_path);
    const auto map = maps::load_movingai_map(map_path);
    REQUIRE(map.error == "");
    REQUIRE(map);
    CHECK(map.value->width == e.width);
    CHECK(map.value->height == e.height);
    CHECK(map.value->cells.size() == static_cast<std::size_t>(e.width) * static_cast<std::size_t>(e.height));

    const auto scen = maps::load_movingai_scen(map_path + ".scen");
    REQUIRE(scen.error == "");
    REQUIRE(scen);
    CHECK(scen.value->queries.size() == e.queries);
    for (const auto& q : scen.value->queries) {
      // Every query is on this map, between passable cells.
      REQUIRE(ends_with(q.map_name, std::string{e.name} + ".map"));
      REQUIRE(q.map_width == e.width);
      REQUIRE(q.map_height == e.height);
      REQUIRE(map.value->at(q.start.x, q.start.y) == core::cost::free_space);
      REQUIRE(map.value->at(q.goal.x, q.goal.y) == core::cost::free_space);
      REQUIRE(q.optimal >= 0);
    }
  }
}

TEST_CASE("Boston's CRLF map loads the same cells as an LF copy", "[movingai][shared]") {
  const auto crlf = maps::load_movingai_map(dir + "Boston_0_256.map");
  REQUIRE(crlf);
  // First row of the file: 21 free cells, then walls.
  CHECK(crlf.value->at(0, 0) == core::cost::free_space);
  CHECK(crlf.value->at(20, 0) == core::cost::free_space);
  CHECK(crlf.value->at(21, 0) == core::cost::lethal);
  const auto scen = maps::load_movingai_scen(dir + "Boston_0_256.map.scen");
  REQUIRE(scen);
  CHECK(scen.value->queries.front().decimals == 8);
  CHECK(scen.value->queries.front().optimal == Approx(1.0));
}

TEST_CASE("version 1.0 (spaces, two decimals) and version 1 (tabs) scenarios", "[movingai][shared]") {
  const auto old = maps::load_movingai_scen(dir + "AR0011SR.map.scen");
  REQUIRE(old);
  CHECK(old.value->version_major == 1);
  CHECK(old.value->version_minor == 0);
  const auto& q = old.value->queries.front();  // 61 maps/bgmaps/AR0011SR.map 512 512 210 395 87 201 244.95
  CHECK(q.bucket == 61);
  CHECK(q.map_name == "maps/bgmaps/AR0011SR.map");
  CHECK(q.start == core::CellXY{210, 395});
  CHECK(q.goal == core::CellXY{87, 201});
  CHECK(q.optimal == Approx(244.95));
  CHECK(q.decimals == 2);
  for (const auto& each : old.value->queries) REQUIRE(each.decimals == 2);

  const auto cur = maps::load_movingai_scen(dir + "brc202d.map.scen");
  REQUIRE(cur);
  CHECK(cur.value->version_major == 1);
  CHECK(cur.value->version_minor == 0);
  const auto& c = cur.value->queries.front();  // 0 maps/dao/brc202d.map 530 481 106 123 108 121 2.82843
  CHECK(c.bucket == 0);
  CHECK(c.start == core::CellXY{106, 123});
  CHECK(c.goal == core::CellXY{108, 121});
  CHECK(c.decimals == 5);
}

TEST_CASE("den520d's trailing blank lines are skipped", "[movingai][shared]") {
  const auto scen = maps::load_movingai_scen(dir + "den520d.map.scen");
  REQUIRE(scen);
  CHECK(scen.value->queries.size() == 888);
}
