// ARIA / MobileSim maps: header keywords, LINES and DATA rasterised at the chosen resolution
// (walls without diagonal gaps), the frame at MinPos, and errors for bad counts and bounds.
#include <catch2/catch.hpp>
#include <queue>
#include <set>
#include <string>
#include <utility>

#include "fastnav/maps/aria_map.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;

namespace {

const std::string small_map =
    "2D-Map\n"
    "MinPos: 0 0\n"
    "MaxPos: 900 400\n"
    "NumPoints: 1\n"
    "PointsAreSorted: true\n"
    "Resolution: 100\n"
    "NumLines: 1\n"
    "Cairn: RobotHome 100 100 0.0 \"\" ICON \"home\"\n"
    "LINES\n"
    "0 0 900 0\n"
    "DATA\n"
    "450 250\n";

maps::LoadedMap parsed(const std::string& text, double resolution_m = 0.0) {
  maps::LoadOptions options;
  options.resolution_m = resolution_m;
  auto r = maps::parse_aria_map(text, options);
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

std::string error_of(const std::string& text) { return maps::parse_aria_map(text).error; }

std::set<std::pair<int, int>> lethal_cells(const maps::GridMap& g) {
  std::set<std::pair<int, int>> out;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (g.at(x, y) == cost::lethal) out.insert({x, y});
    }
  }
  return out;
}

// True if every lethal cell is reachable from `from` through lethal cells sharing an edge.
bool four_connected(const std::set<std::pair<int, int>>& cells, std::pair<int, int> from) {
  std::set<std::pair<int, int>> seen{from};
  std::queue<std::pair<int, int>> todo;
  todo.push(from);
  while (!todo.empty()) {
    const auto [x, y] = todo.front();
    todo.pop();
    for (const auto& n : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1}, std::pair{x, y - 1}}) {
      if (cells.count(n) != 0 && seen.insert(n).second) todo.push(n);
    }
  }
  return seen.size() == cells.size();
}

}  // namespace

TEST_CASE("a small ARIA map: a wall along the bottom and one point", "[aria]") {
  const maps::LoadedMap m = parsed(small_map);
  CHECK(m.format == maps::MapFormat::aria);
  CHECK(m.grid.width == 10);  // 0..900 mm in 100 mm cells
  CHECK(m.grid.height == 5);
  CHECK(m.frame.resolution_m == 0.1);
  CHECK(m.frame.origin_x_m == 0.0);
  CHECK(m.frame.origin_y_m == 0.0);
  std::set<std::pair<int, int>> expected{{4, 2}};  // (450, 250) mm: column 4, row 2 from the bottom of 5
  for (int x = 0; x < 10; ++x) expected.insert({x, 4});
  CHECK(lethal_cells(m.grid) == expected);
  for (const fastnav::core::Cost c : m.grid.cells) CHECK((c == cost::free_space || c == cost::lethal));
  // The point's cell centre is where the point is, within half a cell.
  const maps::PointM centre = maps::cell_centre_m(m.frame, m.grid.height, {4, 2});
  CHECK(centre.x == Approx(0.45));
  CHECK(centre.y == Approx(0.25));
}

TEST_CASE("ARIA: the frame's origin is MinPos in metres; the resolution is the caller's", "[aria]") {
  const maps::LoadedMap m = parsed("2D-Map-Ex4\nMinPos: -1000 -500\nMaxPos: 1000 500\nDATA\n-1000 -500\n999 499\n", 0.05);
  CHECK(m.frame.origin_x_m == -1.0);
  CHECK(m.frame.origin_y_m == -0.5);
  CHECK(m.frame.resolution_m == 0.05);
  CHECK(m.grid.width == 41);
  CHECK(m.grid.height == 21);
  CHECK(lethal_cells(m.grid) == std::set<std::pair<int, int>>{{0, 20}, {39, 1}});
}

TEST_CASE("ARIA: LineMinPos / LineMaxPos widen the grid; without bounds the data's own are used", "[aria]") {
  const maps::LoadedMap wide = parsed(
      "2D-Map\nMinPos: 0 0\nMaxPos: 500 500\nLineMinPos: -500 0\nLineMaxPos: 500 500\n"
      "LINES\n-500 0 -500 500\n");
  CHECK(wide.frame.origin_x_m == -0.5);
  CHECK(wide.grid.width == 11);
  const maps::LoadedMap bare = parsed("2D-Map\nDATA\n200 300\n700 800\n");
  CHECK(bare.frame.origin_x_m == 0.2);
  CHECK(bare.frame.origin_y_m == 0.3);
  CHECK(bare.grid.width == 6);
  CHECK(bare.grid.height == 6);
}

TEST_CASE("ARIA: a 45-degree wall through cell corners has no diagonal gaps", "[aria]") {
  const maps::LoadedMap m = parsed("2D-Map\nMinPos: 0 0\nMaxPos: 900 900\nLINES\n0 0 900 900\n");
  const auto cells = lethal_cells(m.grid);
  // The ten diagonal cells and, at each of the nine corners crossed, both cells beside it.
  CHECK(cells.size() == 28);
  CHECK(four_connected(cells, {0, 9}));
}

TEST_CASE("ARIA: shallow and steep walls are 4-connected from end to end", "[aria]") {
  for (const char* line : {"0 0 1900 700", "50 1850 1950 1150", "1234 77 1001 1999", "1999 0 0 1999"}) {
    INFO(line);
    const maps::LoadedMap m = parsed(std::string{"2D-Map\nMinPos: 0 0\nMaxPos: 1999 1999\nLINES\n"} + line + "\n");
    const auto cells = lethal_cells(m.grid);
    REQUIRE_FALSE(cells.empty());
    CHECK(four_connected(cells, *cells.begin()));
  }
}

TEST_CASE("ARIA: blank lines and CRLF are fine; unknown keywords are read past", "[aria]") {
  const maps::LoadedMap m = parsed(
      "2D-Map\r\nMinPos: 0 0\r\n\r\nMaxPos: 100 100\r\nMapInfo: Anything \"at all\"\r\n"
      "SourceTimeStamp: 123\r\nDATA\r\n50 50\r\n\r\n");
  CHECK(m.grid.width == 2);
  CHECK(lethal_cells(m.grid) == std::set<std::pair<int, int>>{{0, 1}});
}

TEST_CASE("ARIA: bad counts, bounds and fields give errors with their lines", "[aria]") {
  CHECK(error_of("2D-Map\nMinPos: 0 0\nMaxPos: 900 900\nNumPoints: 3\nDATA\n1 1\n2 2\n") ==
        "line 4: NumPoints is 3 but DATA has 2 points");
  CHECK(error_of("2D-Map\nNumLines: 2\nMinPos: 0 0\nMaxPos: 9 9\nLINES\n0 0 9 9\n") ==
        "line 2: NumLines is 2 but LINES has 1 lines");
  CHECK(error_of("2D-Map\nNumPoints: -1\n") == "line 2: NumPoints must be a count >= 0, got '-1'");
  CHECK(error_of("2D-Map\nMinPos: 0 0\nMaxPos: 900 900\nDATA\n5000 0\n") ==
        "line 5: point (5000, 0) is outside the map's MinPos / MaxPos");
  CHECK(error_of("2D-Map\nMinPos: 0 0\nMaxPos: 900 900\nLINES\n0 0 901 0\n") ==
        "line 5: line end outside the map's MinPos / MaxPos (and LineMinPos / LineMaxPos)");
  CHECK(error_of("3D-Map\n") == "line 1: expected '2D-Map', got '3D-Map'");
  CHECK(error_of("") == "line 1: file is empty: expected '2D-Map'");
  CHECK(error_of("2D-Map\nMinPos: 0\n") == "line 2: MinPos: expects 2 values, got 1");
  CHECK(error_of("2D-Map\nMinPos: 0 0\nMinPos: 1 1\n") == "line 3: duplicate MinPos (first on line 2)");
  CHECK(error_of("2D-Map\nMinPos: 0 zero\n") == "line 2: y is not an integer (millimetres): 'zero'");
  CHECK(error_of("2D-Map\nMinPos: 0 0\n") == "line 2: MinPos and MaxPos must be given together");
  CHECK(error_of("2D-Map\nMinPos: 10 0\nMaxPos: 0 10\n") == "line 3: MinPos / MaxPos: the minimum is above the maximum");
  CHECK(error_of("2D-Map\nDATA\n1 2 3\n") == "line 3: expected a point 'x y' (mm), got 3 fields");
  CHECK(error_of("2D-Map\nLINES\n1 2 3\n") == "line 3: expected a line 'x1 y1 x2 y2' (mm), got 3 fields");
  CHECK(error_of("2D-Map\nDATA\n1 1\nDATA\n2 2\n") == "line 4: second DATA section");
  CHECK(error_of("2D-Map\nthis is not a keyword\n") ==
        "line 2: expected 'Keyword: ...', LINES or DATA, got 'this is not a keyword'");
  CHECK(error_of("2D-Map\nResolution: 0\n") == "line 2: Resolution must be a positive integer (mm), got '0'");
  CHECK(error_of("2D-Map\nDATA\n99999999999 0\n") == "line 3: x is out of range: '99999999999'");
  CHECK(error_of("2D-Map\n") == "line 1: no MinPos / MaxPos and no points or lines: the map has no extent");
  CHECK(error_of("2D-Map\nMinPos: -1000000000 -1000000000\nMaxPos: 1000000000 1000000000\n") ==
        "the map's extent, 2000000000 x 2000000000 mm at 0.100000 m a cell, needs more than the limit of 67108864 cells: "
        "use a coarser resolution");
  maps::LoadOptions bad;
  bad.resolution_m = -1;
  CHECK(maps::parse_aria_map(small_map, bad).error == "resolution must be finite and > 0, got -1.000000");
}

TEST_CASE("load_aria_map names the file", "[aria]") {
  const maps::test::TempDir dir;
  const std::string path = dir.write("bad.map", std::string{"2D-Map\nNumPoints: 1\n"});
  CHECK(maps::load_aria_map(path).error == path + ": line 2: NumPoints is 1 but DATA has 0 points");
  const std::string good = dir.write("good.map", small_map);
  REQUIRE(maps::load_aria_map(good).error == "");
}
