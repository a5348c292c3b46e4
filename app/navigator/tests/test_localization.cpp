// The navigator localized on the known map (issue 15): whole runs on the simulator with the
// realism's odometry and sonar errors, the belief checked against the simulator's truth every
// cycle. The truth is the judge: the controller never sees it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

#include "fastnav/host_sim/model/realism.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/nav_host/profiles.hpp"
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
  float max_pose_error_m = 0.0F;   ///< belief against truth, over every cycle
  float final_pose_error_m = 0.0F;
  float final_goal_error_m = 0.0F;  ///< the truth's distance to the goal at the end
  std::uint64_t collisions = 0;
};

/// Runs the scenario with the robot truly at `true_start` (the navigator is told s.start), at
/// `realism`, with the fastnav profile (localization on unless `localize` is false).
Outcome run(const scenarios::Scenario& s, const core::Pose2& true_start, const char* realism, bool localize,
            std::uint64_t seed, void (*tune)(nav::Profile&) = nullptr) {
  std::optional<host_sim::World> world = host_sim::World::copy_of(s.world->view(), s.frame);
  REQUIRE(world);
  host_sim::SimulatedBaseOptions options;
  options.model.seed = seed;
  const std::optional<host_sim::Realism> level = host_sim::named_realism(realism);
  REQUIRE(level);
  host_sim::apply_realism(options.model, *level);
  host_sim::SimulatedBase base(*world, true_start, options);
  REQUIRE(base.connect(0) == hal::BaseStatus::ok);
  nav::Navigator navigator(base, test::host_storage(), kClock);
  nav::NavigatorSetup setup;
  const core::GridView known = s.known->view();
  setup.known_map = &known;
  setup.frame = s.frame;
  setup.start = s.start;
  setup.goal = s.goal;
  setup.profile = *nav_host::named_profile("fastnav");
  setup.profile.localization = localize;
  if (tune != nullptr) tune(setup.profile);
  REQUIRE(navigator.start(setup) == nav::StartError::none);
  Outcome out;
  const auto error = [&] { return (navigator.pose().position - base.model().true_pose().position).norm(); };
  for (;;) {
    const nav::NavState state = navigator.step();
    // The first cycles may start off (the stated start is wrong): judge the track after 5 s.
    if (navigator.report().time_s > 5.0) out.max_pose_error_m = std::max(out.max_pose_error_m, error());
    if (nav::is_terminal(state)) {
      out.state = state;
      break;
    }
  }
  out.final_pose_error_m = error();
  out.final_goal_error_m = (base.model().true_pose().position - s.goal).norm();
  out.collisions = base.model().contact_episodes();
  return out;
}

core::Pose2 offset(const core::Pose2& p, float dx, float dy, float dheading_deg) {
  return core::Pose2{p.position + core::Vec2{dx, dy}, p.heading + core::deg_to_rad(dheading_deg)};
}

}  // namespace

TEST_CASE("navigator: localization converges from a start 0.2 m and 8 degrees off what the robot is told") {
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::paper_room(2, options.model.robot.body);
  const auto [dx, dy, dh] = GENERATE(table<float, float, float>({{0.15F, -0.12F, 8.0F}, {-0.12F, 0.15F, -8.0F}}));
  // The stated start's spread must cover the offset (the "stated uncertainty").
  nav::Profile p = *nav_host::named_profile("fastnav");
  REQUIRE(p.start_sigma_m >= 0.10F);
  const Outcome o = run(s, offset(s.start, dx, dy, dh), "typical", true, 3);
  INFO("offset " << dx << ", " << dy << ", " << dh << " deg");
  CHECK(o.state == nav::NavState::arrived);
  CHECK(o.collisions == 0);
  CHECK(o.max_pose_error_m < 0.15F);
  CHECK(o.final_pose_error_m < 0.10F);
  CHECK(o.final_goal_error_m < 0.20F);
}

TEST_CASE("navigator: dead reckoning keeps a wrong start to the end; localization does not") {
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::paper_room(1, options.model.robot.body);
  const core::Pose2 truth = offset(s.start, 0.15F, -0.12F, 0.0F);
  const Outcome dead = run(s, truth, "ideal", false, 1);
  const Outcome localized = run(s, truth, "ideal", true, 1);
  CHECK(dead.final_pose_error_m > 0.15F);  // exact odometry: the start's error stays
  CHECK(localized.final_pose_error_m < 0.10F);
  CHECK(localized.state == nav::NavState::arrived);
}

TEST_CASE("navigator: localization tracks the 100 m office at typical realism (187 m driven)") {
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::office_1000(options.model.robot.body);
  const Outcome localized = run(s, s.start, "typical", true, 1);
  CHECK(localized.state == nav::NavState::arrived);
  CHECK(localized.collisions == 0);
  CHECK(localized.max_pose_error_m < 0.30F);
  CHECK(localized.final_goal_error_m < 0.15F);
  // The same run on dead reckoning drifts metres off and never gets there.
  const Outcome dead = run(s, s.start, "typical", false, 1);
  CHECK(dead.state != nav::NavState::arrived);
  CHECK(dead.max_pose_error_m > 1.0F);
}

TEST_CASE("navigator: a box a closer look forgets does not drag the pose, nor look-rounds the heading (random 315, 5 at typical)") {
  // Seed 315: an unknown box fills the doorway to the goal. Each closer look forgets the box's
  // marks; its echoes, scored against the door's posts, dragged the pose 0.36 m off. Seed 5:
  // boxed in among unknown boxes, ten look-rounds in one place turned the heading 20 degrees.
  const std::uint64_t seed = GENERATE(as<std::uint64_t>{}, 315, 5);
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::random_scenario(seed, options.model.robot.body);
  REQUIRE_FALSE(s.goal_reachable_in_truth);
  const Outcome o = run(s, s.start, "typical", true, seed);  // the default profile: both keys on
  INFO("seed " << seed);
  CHECK(o.state == nav::NavState::unreachable);
  CHECK(o.collisions == 0);
  CHECK(o.max_pose_error_m < 0.15F);
}

TEST_CASE("navigator: a box corner lost in the sonars' blind gap is not touched (random 385 at typical)") {
  // Seed 385: passing a box's corner with the box on its left, the robot turns into it. The
  // corner was heard at the edge of a few cones (weak evidence, not yet marked) and then sat in
  // the gap between the 50 and 90 degree sonars; the monitor keeps the disc off such cells.
  const std::uint64_t seed = 385;
  host_sim::SimulatedBaseOptions options;
  const scenarios::Scenario s = scenarios::random_scenario(seed, options.model.robot.body);
  REQUIRE_FALSE(s.goal_reachable_in_truth);
  const Outcome o = run(s, s.start, "typical", true, seed);
  CHECK(o.state == nav::NavState::unreachable);
  CHECK(o.collisions == 0);
  // Without it, the graze.
  const Outcome without = run(s, s.start, "typical", true, seed, [](nav::Profile& p) { p.monitor_suspect_log_odds = 0; });
  CHECK(without.collisions > 0);
}
