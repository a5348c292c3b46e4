#include <catch2/catch.hpp>

#include "fastnav/core/disc_contact.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/p2dx_body.hpp"
#include "reference_bfs.hpp"

using namespace fastnav;

namespace {
const core::RobotBody& kBody = test::p2dx_body();  // the simulated robot's: the 2DX
}  // namespace

TEST_CASE("office-1000: 1000 x 1000 cells, start and goal far apart with clearance, reachable") {
  const scenarios::Scenario s = scenarios::office_1000(kBody);
  REQUIRE(s.known != nullptr);
  CHECK(s.name == "office-1000");
  CHECK(s.known->width() == 1000);
  CHECK(s.known->height() == 1000);
  CHECK(s.world->view().width == 1000);
  CHECK(s.world->view().height == 1000);
  CHECK((s.goal - s.start.position).norm() > 100.0F);
  CHECK(core::disc_free(s.world->view(), s.frame, s.start.position, 0.35F));
  CHECK(core::disc_free(s.world->view(), s.frame, s.goal, 0.35F));
  CHECK(s.unknown_obstacles.size() >= 5);
  CHECK(s.goal_reachable_in_truth);
  CHECK(scenarios::test::bfs_reachable(s.world->view(), s.frame, s.start.position, s.goal, kBody.radius_m));
  CHECK(s.truth_path_length_m > 134.0);  // at least the straight line
  // Walls and corridors: a fair share of the map is wall, and the known map lacks the boxes.
  std::size_t lethal = 0;
  for (std::int32_t y = 0; y < 1000; ++y)
    for (std::int32_t x = 0; x < 1000; ++x) lethal += s.known->at({x, y}) == core::cost::lethal ? 1U : 0U;
  CHECK(lethal > 50000);
  CHECK(lethal < 300000);
  CHECK(scenarios::test::cells_differing(s.world->view(), s.known->view()) > 0);
}
