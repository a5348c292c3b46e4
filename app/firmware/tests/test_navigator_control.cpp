// The firmware's BoardControl over the one navigator, on the host simulator: a run refused
// while the robot's link is not open, a run to the goal with its status (and no heap use), a
// run stopped by the host and one that goes on from where it stopped.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "alloc_counter.hpp"
#include "fastnav/firmware/navigator_control.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/navigator/storage.hpp"
#include "fastnav_test/steady_clock.hpp"

namespace {

using namespace fastnav;
namespace hl = host_link;

const core::Pose2 kStart{core::Vec2{1.0F, 1.0F}, 1.5707964F};
const core::Vec2 kGoal{4.5F, 6.5F};

/// A 6 m x 8 m room (the known map), and the same room with a box the map lacks (the truth).
struct Room {
  host_sim::World known = host_sim::World::room(6.0F, 8.0F);
  host_sim::World truth = host_sim::World::room(6.0F, 8.0F);
  Room() {
    for (std::int32_t y = 30; y <= 36; ++y)
      for (std::int32_t x = 20; x <= 28; ++x) truth.grid().set({x, y}, core::cost::lethal);
  }
};

struct Rig {
  Room room;
  test::SteadyClock clock;
  std::unique_ptr<nav::NavigatorStorage<96>> storage = std::make_unique<nav::NavigatorStorage<96>>();
  host_sim::SimulatedBase base{room.truth, kStart};
  nav::Navigator navigator{base, *storage, clock};
  firmware::NavigatorControl control{navigator, base, nav::Profile{}};
  core::GridView map = room.known.view();

  std::optional<hl::ErrorCode> start(const std::optional<core::Pose2>& from, const core::Vec2& goal) {
    return control.start_run(map, room.known.frame(), from, goal);
  }
  /// Steps until the run ends or `cycles` cycles passed; the cycles stepped.
  int step_for(int cycles) {
    int n = 0;
    while (n < cycles && control.step()) ++n;
    return n;
  }
};

double distance_mm(const hl::Status& s, const core::Vec2& p) {
  return std::hypot(s.pose.x_mm - static_cast<double>(p.x()) * 1000.0, s.pose.y_mm - static_cast<double>(p.y()) * 1000.0);
}

}  // namespace

TEST_CASE("firmware: a goal while the robot's link is not open is refused with no_robot, and nothing runs") {
  Rig rig;
  CHECK(rig.start(kStart, kGoal) == hl::ErrorCode::no_robot);
  CHECK_FALSE(rig.control.running());
  CHECK_FALSE(rig.control.step());
  CHECK(rig.control.status().state == hl::BoardState::idle);
}

TEST_CASE("firmware: NavigatorControl drives a run to the goal, reports it as the host link's status, allocates nothing") {
  Rig rig;
  REQUIRE(rig.base.connect(0) == hal::BaseStatus::ok);
  test::start_counting();
  const std::optional<hl::ErrorCode> refused = rig.start(kStart, kGoal);
  const bool running = rig.control.running();
  const bool busy = rig.start(kStart, kGoal) == hl::ErrorCode::busy;
  const int cycles = rig.step_for(3000);
  const test::AllocCounts heap = test::stop_counting();
  REQUIRE_FALSE(refused);
  CHECK(running);
  CHECK(busy);
  CHECK(heap.total() == 0);
  CHECK_FALSE(rig.control.running());
  const hl::Status s = rig.control.status();
  CHECK(s.state == hl::BoardState::arrived);
  CHECK(s.reason_length == 0);
  CHECK(distance_mm(s, kGoal) < 250.0);
  CHECK(s.goal.x_mm == 4500);
  CHECK(s.goal.y_mm == 6500);
  CHECK(s.cycles == static_cast<std::uint32_t>(cycles));
  CHECK(s.path_length_mm > 6000);  // at least the straight line's 6.4 m, less the tolerance
  CHECK(s.time_ms > 10000);
  CHECK(s.time_ms == static_cast<std::uint32_t>(std::lround(rig.navigator.report().time_s * 1000.0)));
}

TEST_CASE("firmware: a run stopped by the host reads idle with its reason; the next goes on from where it stopped") {
  Rig rig;
  REQUIRE(rig.base.connect(0) == hal::BaseStatus::ok);
  REQUIRE_FALSE(rig.start(kStart, kGoal));
  REQUIRE(rig.step_for(60) == 60);
  rig.control.stop();
  CHECK_FALSE(rig.control.running());
  const hl::Status stopped = rig.control.status();
  CHECK(stopped.state == hl::BoardState::idle);
  CHECK(stopped.reason_text() == "stopped by the host");
  CHECK(distance_mm(stopped, kStart.position) > 500.0);  // it had driven off
  // No start: from the pose the controller believes, not from kStart again.
  REQUIRE_FALSE(rig.start(std::nullopt, kGoal));
  CHECK(rig.control.status().reason_length == 0);
  rig.step_for(3000);
  const hl::Status s = rig.control.status();
  CHECK(s.state == hl::BoardState::arrived);
  CHECK(distance_mm(s, kGoal) < 250.0);
  const core::Pose2 truth = rig.base.model().true_pose();
  CHECK((truth.position - kGoal).norm() < 0.3F);  // the belief and the truth agree (exact odometry)
}
