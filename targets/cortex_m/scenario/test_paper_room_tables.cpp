// The image's constant paper room is the app's paper room (app/scenarios), cell for cell: the
// known map is paper_room(0)'s, the truth paper_room(2)'s world, and the start and goal cells
// hold the scenario's start and goal poses.
#include <catch2/catch.hpp>

#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "paper_room.hpp"

using namespace fastnav;
using namespace fastnav::cortex_m;

TEST_CASE("paper room tables: the app's paper room, cell for cell", "[scenario]") {
  const core::RobotBody& body = pioneer::pioneer_2dx().robot.body;  // the image's robot
  const scenarios::Scenario known = scenarios::paper_room(0, body);
  const scenarios::Scenario truth = scenarios::paper_room(2, body);
  REQUIRE(known.known->width() == kRoomWidth);
  REQUIRE(known.known->height() == kRoomHeight);
  REQUIRE(truth.world->view().width == kRoomWidth);
  REQUIRE(truth.world->view().height == kRoomHeight);
  CHECK(known.frame.resolution_m == kCellM);
  const core::GridView k = view_of(kKnownRoom), t = view_of(kTruthRoom);
  std::size_t box_cells = 0;
  for (std::int32_t y = -1; y <= kRoomHeight; ++y)
    for (std::int32_t x = -1; x <= kRoomWidth; ++x) {
      INFO("cell " << x << "," << y);
      REQUIRE(int{k.cells[k.index({x, y})]} == int{known.known->at({x, y})});
      REQUIRE(int{t.cells[t.index({x, y})]} == int{truth.world->view().at({x, y})});
      box_cells += k.at({x, y}) != t.at({x, y});
    }
  CHECK(box_cells == 2U * 6U * 6U);  // O1 and O2, 0.6 m a side
  CHECK(truth.frame.cell_of(truth.start.position) == kStartCell);
  CHECK(truth.frame.cell_of(truth.goal) == kGoalCell);
  CHECK(truth.start.heading == kStartHeadingRad);
}
