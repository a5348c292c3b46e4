#include <catch2/catch.hpp>

#include "fastnav/core/disc_contact.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/p2dx_body.hpp"
#include "reference_bfs.hpp"

using namespace fastnav;

namespace {
const core::RobotBody& kBody = test::p2dx_body();  // the simulated robot's: the 2DX
}  // namespace

namespace {
constexpr std::uint64_t kSeeds = 50;

bool boxes_in_world_only(const scenarios::Scenario& s) {
  for (const scenarios::Box& b : s.unknown_obstacles) {
    const scenarios::CellRange r = scenarios::cells_of(b, s.frame);
    for (std::int32_t y = r.lo.y; y <= r.hi.y; ++y)
      for (std::int32_t x = r.lo.x; x <= r.hi.x; ++x)
        if (s.world->view().at({x, y}) != core::cost::lethal || s.known->at({x, y}) != core::cost::free_space)
          return false;
  }
  return true;
}
}  // namespace

TEST_CASE("random: the same seed gives the same scenario, another seed another one") {
  for (std::uint64_t seed : {1ULL, 2ULL, 5ULL, 10ULL, 12345ULL}) {
    CAPTURE(seed);
    const scenarios::Scenario a = scenarios::random_scenario(seed, kBody), b = scenarios::random_scenario(seed, kBody);
    REQUIRE(a.known->width() == b.known->width());
    REQUIRE(a.known->height() == b.known->height());
    CHECK(scenarios::test::cells_differing(a.known->view(), b.known->view()) == 0);
    CHECK(scenarios::test::cells_differing(a.world->view(), b.world->view()) == 0);
    CHECK(a.start.position == b.start.position);
    CHECK(a.start.heading == b.start.heading);
    CHECK(a.goal == b.goal);
    CHECK(a.unknown_obstacles == b.unknown_obstacles);
    CHECK(a.goal_reachable_in_truth == b.goal_reachable_in_truth);
  }
  const scenarios::Scenario a = scenarios::random_scenario(3, kBody), b = scenarios::random_scenario(4, kBody);
  CHECK((a.known->width() != b.known->width() || a.known->height() != b.known->height() || a.goal != b.goal));
}

TEST_CASE("random: 50 seeds give sound scenarios") {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    const scenarios::Scenario s = scenarios::random_scenario(seed, kBody);
    REQUIRE(s.known != nullptr);
    CHECK(s.name == "random");
    REQUIRE(s.world != nullptr);
    const core::Vec2 size = s.frame.resolution_m * core::Vec2{static_cast<float>(s.world->width()), static_cast<float>(s.world->height())};
    if (seed % 2 == 1) {  // rooms: 6-12 m a side
      CHECK(size.x() >= 5.99F);
      CHECK(size.x() <= 12.01F);
      CHECK(size.y() >= 5.99F);
      CHECK(size.y() <= 12.01F);
    }
    CHECK(core::disc_free(s.world->view(), s.frame, s.start.position, 0.35F));
    CHECK(core::disc_free(s.world->view(), s.frame, s.goal, 0.35F));
    CHECK((s.goal - s.start.position).norm() >= 3.0F);
    CHECK(s.unknown_obstacles.size() >= 2);
    CHECK(s.unknown_obstacles.size() <= 6);
    for (const scenarios::Box& b : s.unknown_obstacles) {
      CHECK(b.x1 - b.x0 >= 0.29F);
      CHECK(b.x1 - b.x0 <= 0.81F);
      CHECK(b.y1 - b.y0 >= 0.29F);
      CHECK(b.y1 - b.y0 <= 0.81F);
    }
    CHECK(boxes_in_world_only(s));
    // The known map has the start and goal free too (the controller must be able to begin).
    CHECK(s.known->at(s.frame.cell_of(s.start.position)) == core::cost::free_space);
    CHECK(s.known->at(s.frame.cell_of(s.goal)) == core::cost::free_space);
  }
}

TEST_CASE("random: reachability in the truth agrees with an independent BFS, and both answers occur") {
  int reachable = 0, unreachable = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    const scenarios::Scenario s = scenarios::random_scenario(seed, kBody);
    const bool bfs = scenarios::test::bfs_reachable(s.world->view(), s.frame, s.start.position, s.goal, kBody.radius_m);
    CHECK(s.goal_reachable_in_truth == bfs);
    // Only the seeds that wall the goal off may be unreachable; the known map always has a way.
    if (seed % 5 != 0) CHECK(s.goal_reachable_in_truth);
    CHECK(scenarios::test::bfs_reachable(s.known->view(), s.frame, s.start.position, s.goal, kBody.radius_m));
    CHECK((s.truth_path_length_m > 0.0) == s.goal_reachable_in_truth);
    (s.goal_reachable_in_truth ? reachable : unreachable) += 1;
  }
  CHECK(reachable >= 35);
  CHECK(unreachable >= 5);
}
