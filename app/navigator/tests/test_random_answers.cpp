// Whole runs on random scenarios with exact odometry whose verdicts were wrong (issue 15, part
// 3): the navigator must arrive wherever the ground truth says the goal is reachable.
// - 1594, 1838: a goal 0.35 m beside a wall; oblique echoes of that wall marked cells whose
//   inflation covered the goal, and every closer look marked them again (goal_blocked).
// - 973, 1276: a doorway narrowed by an unknown box but still passable; echoes of the door
//   frame closed it, and the recoveries ended "boxed in".
// - 551, 1113, 1523: gaps beside a box too narrow to pass, with another way round: once the
//   door frames' echoes no longer closed them, the robot tried them without end (boxed in, or
//   a time-out), so a place the robot could not pass is now marked, and a recovery's own
//   time no longer counts against the next path's progress.
// - 1113, 1803, 1866 (with look-rounds both ways and the localizer skipping doubt zones): a
//   path through a cell the planner admitted but the collision monitor's margin refused stood
//   the robot still until it gave up; the planner's inscribed radius now leaves such cells out,
//   and a robot the monitor holds still may creep to its stop margin.
#include <catch2/catch.hpp>

#include <memory>
#include <optional>
#include <string>

#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/nav_host/profiles.hpp"
#include "fastnav/nav_host/run_recorder.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "fastnav/navigator/navigator.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/steady_clock.hpp"
#include "host_storage.hpp"

namespace {

using namespace fastnav;

const test::SteadyClock kClock;

struct Outcome {
  nav::NavState state = nav::NavState::idle;
  std::string log;  ///< the navigator's trace
};

/// `fastnav sim --scenario random --seed N`: the simulator's sonar noise drawn from the same seed,
/// exact odometry (the default model), the default profile.
Outcome run_random(std::uint64_t seed) {
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::random_scenario(seed, options.model.robot.body);
  std::optional<host_sim::World> world = host_sim::World::copy_of(s.world->view(), s.frame);
  REQUIRE(world);
  options.model.seed = seed;
  host_sim::SimulatedBase base(*world, s.start, options);
  REQUIRE(base.connect(0) == hal::BaseStatus::ok);
  nav::Navigator navigator(base, test::host_storage(), kClock);
  Outcome out;
  nav_host::RunRecorder recorder([&out](const std::string& line) { out.log += line + "\n"; });
  nav::NavigatorSetup setup;
  const core::GridView known = s.known->view();
  setup.known_map = &known;
  setup.frame = s.frame;
  setup.start = s.start;
  setup.goal = s.goal;
  setup.profile = *nav_host::named_profile("fastnav");
  setup.observer = &recorder;
  REQUIRE(navigator.start(setup) == nav::StartError::none);
  out.state = navigator.run();
  return out;
}

}  // namespace

TEST_CASE("navigator: random rooms whose goal is reachable in the truth are arrived at (issue 15's wrong answers)") {
  const std::uint64_t seed = GENERATE(as<std::uint64_t>{}, 1594, 1838, 973, 1276, 551, 1113, 1523, 1803, 1866);
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::random_scenario(seed, options.model.robot.body);
  REQUIRE(s.goal_reachable_in_truth);
  const Outcome o = run_random(seed);
  INFO("seed " << seed << "\n" << o.log);
  CHECK(o.state == nav::NavState::arrived);
}
