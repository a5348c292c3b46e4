// ARIA maps' named points: Cairn goals (with and without heading), docks and homes, in map-frame
// metres, names with blanks and escaped quotes; the other Cairn types read past; errors.
#include <catch2/catch.hpp>
#include <string>

#include "fastnav/maps/aria_map.hpp"
#include "fastnav/maps/load.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;

namespace {

const std::string points_map =
    "2D-Map-Ex4\n"
    "MinPos: -2000 -1000\n"
    "MaxPos: 6000 4000\n"
    "NumPoints: 0\n"
    "NumLines: 0\n"
    "Cairn: Goal 1500 2500 0 \"\" ICON \"room1\"\n"
    "Cairn: GoalWithHeading -1200 -500 90.000000 \"a note\" ICON \"Taller 2\"\n"
    "Cairn: ForbiddenLine -830 -1506 0.000000 \"\" ICON \"Forbidden Line1\" -830 -1506 -830 -2149\n"
    "Cairn: Goal 4000 3000 45 \"\" ICON \"the \\\"big\\\" hall\"\n"
    "Cairn: Dock 500 250 180.5 \"\" ICON \"dock1\"\n"
    "Cairn: RobotHome 1000 1000 -90 \"\" ICON \"home\"\n"
    "LINES\n"
    "DATA\n";

maps::LoadedMap parsed(const std::string& text) {
  auto r = maps::parse_aria_map(text);
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

}  // namespace

TEST_CASE("aria points: goals, dock and home in map-frame metres, with their headings", "[maps][aria][points]") {
  const maps::LoadedMap m = parsed(points_map);
  REQUIRE(m.points.size() == 5);  // the ForbiddenLine is not a point
  const maps::MapPoint* room1 = maps::find_point(m, maps::PointKind::goal, "room1");
  REQUIRE(room1 != nullptr);
  CHECK(room1->type == "Goal");
  CHECK(room1->position.x == Approx(1.5));
  CHECK(room1->position.y == Approx(2.5));
  CHECK(room1->heading_deg == 0.0);

  const maps::MapPoint* taller = maps::find_point(m, maps::PointKind::goal, "Taller 2");
  REQUIRE(taller != nullptr);
  CHECK(taller->type == "GoalWithHeading");
  CHECK(taller->position.x == Approx(-1.2));
  CHECK(taller->position.y == Approx(-0.5));
  CHECK(taller->heading_deg == Approx(90.0));

  const maps::MapPoint* hall = maps::find_point(m, maps::PointKind::goal, "the \"big\" hall");
  REQUIRE(hall != nullptr);
  CHECK(hall->position.x == Approx(4.0));
  CHECK(hall->heading_deg == Approx(45.0));

  const maps::MapPoint* dock = maps::first_point(m, maps::PointKind::dock);
  REQUIRE(dock != nullptr);
  CHECK(dock->name == "dock1");
  CHECK(dock->position.x == Approx(0.5));
  CHECK(dock->position.y == Approx(0.25));
  CHECK(dock->heading_deg == Approx(180.5));

  const maps::MapPoint* home = maps::first_point(m, maps::PointKind::home);
  REQUIRE(home != nullptr);
  CHECK(home->position.x == Approx(1.0));
  CHECK(home->heading_deg == Approx(-90.0));

  CHECK(maps::find_point(m, maps::PointKind::goal, "Taller") == nullptr);
  CHECK(maps::find_point(m, maps::PointKind::goal, "dock1") == nullptr);  // a dock is not a goal
  CHECK(maps::point_names(m, maps::PointKind::goal) == "'room1', 'Taller 2', 'the \"big\" hall'");
  CHECK(maps::point_names(m, maps::PointKind::dock) == "'dock1'");
}

TEST_CASE("aria points: through load_map, and absent from a map without Cairn lines", "[maps][aria][points]") {
  const maps::test::TempDir dir;
  const std::string path = dir.write("office.map", points_map);
  const auto r = maps::load_map(path);
  REQUIRE(r);
  CHECK(r.value->format == maps::MapFormat::aria);
  CHECK(r.value->points.size() == 5);
  const auto plain = maps::load_map(dir.write("plain.map", "type octile\nheight 1\nwidth 2\nmap\n..\n"));
  REQUIRE(plain);
  CHECK(plain.value->points.empty());
  CHECK(maps::first_point(*plain.value, maps::PointKind::dock) == nullptr);
  CHECK(maps::point_names(*plain.value, maps::PointKind::goal).empty());
}

TEST_CASE("aria points: RobotHome and Home, a goal without a name, DockLynx is a dock", "[maps][aria][points]") {
  const maps::LoadedMap m = parsed(
      "2D-Map\nMinPos: 0 0\nMaxPos: 1000 1000\n"
      "Cairn: Home 100 200 0 \"\" ICON \"h\"\n"
      "Cairn: Goal 300 300 0\n"
      "Cairn: DockLynx 284 -1886 180.000000 \"\" ICON \"LD_250_dock\"\n"
      "LINES\nDATA\n");
  REQUIRE(m.points.size() == 3);
  CHECK(m.points[0].kind == maps::PointKind::home);
  CHECK(m.points[1].kind == maps::PointKind::goal);
  CHECK(m.points[1].name.empty());
  CHECK(m.points[2].kind == maps::PointKind::dock);
  CHECK(m.points[2].position.y == Approx(-1.886));
}

TEST_CASE("aria points: malformed Cairn points are errors naming the line", "[maps][aria][points]") {
  const auto error_of = [](const std::string& cairn) {
    return maps::parse_aria_map("2D-Map\nMinPos: 0 0\nMaxPos: 1000 1000\n" + cairn + "\nLINES\nDATA\n").error;
  };
  CHECK(error_of("Cairn: Goal 1 2") == "line 4: Cairn: Goal expects X Y TH \"\" ICON \"name\", got 'Goal 1 2'");
  CHECK(error_of("Cairn: Goal x 2 0 \"\" ICON \"a\"") == "line 4: Cairn: Goal x is not a number: 'x'");
  CHECK(error_of("Cairn: Dock 1 2 nan \"\" ICON \"a\"") == "line 4: Cairn: Dock heading is not a number: 'nan'");
  CHECK(error_of("Cairn: Goal 1 2 0 \"\" ICON \"open") == "line 4: Cairn: a quoted field has no closing quote");
  // Types fastnav does not use are read past, whatever they hold.
  CHECK(error_of("Cairn: ForbiddenArea 0 0 0 \"\" ICON \"unterminated").empty());
}
