// The navigator's parts alone, on core grids (no simulator): the route's keep-or-replace rule
// and its questions, the progress clock, the backup room with and without rear sonars, and
// which motion a recovery starts with; the sensed map's known-wall echoes and stuck places.
#include <catch2/catch.hpp>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "backup_room.hpp"
#include "collision_monitor.hpp"
#include "fastnav/core/cost.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/sonar.hpp"
#include "fastnav/navigator/detail/cycle.hpp"
#include "fastnav/navigator/detail/progress.hpp"
#include "fastnav/navigator/detail/recovery.hpp"
#include "fastnav/navigator/detail/route.hpp"
#include "fastnav/navigator/detail/sensed_map.hpp"
#include "fastnav/navigator/detail/trail.hpp"
#include "fastnav/navigator/storage.hpp"
#include "fastnav_test/steady_clock.hpp"

namespace {

using namespace fastnav;
using nav::detail::Cycle;

constexpr std::int32_t kSide = 40;  // a 4 m square at 10 cm

struct World {
  World() {
    (void)grid.resize(kSide, kSide, core::cost::free_space);
    view = grid.view();
    robot.body = {0.25F, 0.425F, 0.25F, 0.25F, 0.33F};
  }
  void wall_x(std::int32_t x) {
    for (std::int32_t y = 0; y < kSide; ++y) grid.set({x, y}, core::cost::lethal);
  }
  Cycle cycle() const {
    return Cycle{profile, robot, frame, view, view, pose, state, driven_m, trajectory};
  }
  core::Grid<kSide, kSide> grid;
  core::GridView view{};
  core::GridFrame frame{};
  nav::Profile profile{};  // the default profile ("fastnav")
  core::RobotDescription robot{};
  core::Pose2 pose{core::Vec2{2.0F, 2.0F}, 0.0F};
  hal::RobotState state{};
  double driven_m = 1.0;
  std::vector<core::Vec2> trajectory;
};

}  // namespace

TEST_CASE("parts: progress restarts its clock on progress and times out without it") {
  nav::detail::Progress p;
  p.start(0);
  p.new_path(5.0F);
  CHECK(p.update(4.0F, 1'000'000, 0.1F, 10.0F));        // 1 m closer: progress
  CHECK(p.recovered() == 1);
  CHECK(p.update(4.0F, 9'000'000, 0.1F, 10.0F));        // 8 s without: waiting
  CHECK_FALSE(p.update(3.95F, 11'500'000, 0.1F, 10.0F));  // 5 cm is not progress; 10.5 s: out
  CHECK(p.update(3.95F, 12'000'000, 0.1F, 10.0F));      // the clock restarted
  CHECK(p.recovered() == 2);                             // no progress: the count runs on
  CHECK(p.update(3.5F, 13'000'000, 0.1F, 10.0F));
  CHECK(p.recovered() == 1);                             // progress cleared it
}

TEST_CASE("parts: the route adopts a plan, keeps it against a periodic plan that is no better, and answers for it") {
  World w;
  const test::SteadyClock clock;
  const auto storage = std::make_unique<nav::NavigatorStorage<kSide>>();
  nav::detail::Route route(*storage, clock);
  route.reset(false, false, w.frame);
  core::CellList<64> pending;
  core::CellSpan none = pending.span();
  const nav::detail::Escape no_escape;
  const core::Vec2 goal_m = w.frame.center_of({30, 20});
  auto first = route.plan(w.view, {20, 20}, {30, 20}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
  REQUIRE(first.result.status == core::PlanStatus::found);
  CHECK(first.adopted);
  CHECK(route.metres().size() == 11);  // the robot's place, cells 21..29, the goal
  CHECK(route.length_m() == Approx(1.0F).margin(0.06F));
  route.locate(w.pose.position);
  CHECK(route.remaining_cost(w.view) == 10 * core::step::straight);
  CHECK_FALSE(route.blocked(w.view));

  // The same plan again, periodically: no better than 0.9 of the rest, so the route stays.
  auto again = route.plan(w.view, {20, 20}, {30, 20}, none, no_escape, w.pose.position, goal_m, true, 0.9F);
  CHECK(again.result.status == core::PlanStatus::found);
  CHECK_FALSE(again.adopted);
  CHECK(route.remaining_cost(w.view) == 10 * core::step::straight);

  // A change beside the route touches it; one 2 m away does not (corridor 0.5 m).
  core::CellList<4> changes;
  core::CellSpan near = changes.span();
  near.push({25, 22});
  CHECK(route.touched_by(near, 0.5F));
  near.clear();
  near.push({25, 40});
  CHECK_FALSE(route.touched_by(near, 0.5F));
  near.overflow = true;
  CHECK(route.touched_by(near, 0.5F));  // an overflowed list cannot say: assume it does

  // A wall across the route blocks it, and its rest costs "blocked".
  w.wall_x(25);
  CHECK(route.blocked(w.view));
  CHECK(route.remaining_cost(w.view) == UINT64_MAX);
  auto walled = route.plan(w.view, {20, 20}, {30, 20}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
  CHECK(walled.result.status == core::PlanStatus::no_path);
  CHECK_FALSE(walled.adopted);
  CHECK_FALSE(route.blocked(w.view));  // no route is left to block
}

TEST_CASE("parts: the route with the jump-point search: its first plan, then D* Lite's repairs; from scratch, every plan") {
  World w;
  const test::SteadyClock clock;
  const auto storage = std::make_unique<nav::NavigatorStorage<kSide>>();
  REQUIRE(storage->jump_point != nullptr);
  nav::detail::Route route(*storage, clock);
  core::CellList<64> pending;
  core::CellSpan none = pending.span();
  const nav::detail::Escape no_escape;
  const core::Vec2 goal_m = w.frame.center_of({30, 25});
  // With D* Lite: the first plan is the jump-point search's (the room is open: a handful of
  // jump points against the A*'s cells), the next is D* Lite's own first search, same cost.
  route.reset(true, true, w.frame);
  const auto first = route.plan(w.view, {10, 10}, {30, 25}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
  REQUIRE(first.result.status == core::PlanStatus::found);
  CHECK(first.adopted);
  CHECK(first.result.expansions <= 4);
  const auto second = route.plan(w.view, {10, 10}, {30, 25}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
  REQUIRE(second.result.status == core::PlanStatus::found);
  CHECK(second.result.cost_units == first.result.cost_units);
  CHECK(second.result.expansions > 4);
  // From scratch: every plan is the jump-point search's.
  route.reset(false, true, w.frame);
  for (int i = 0; i < 2; ++i) {
    const auto p = route.plan(w.view, {10, 10}, {30, 25}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
    CHECK(p.result.cost_units == first.result.cost_units);
    CHECK(p.result.expansions <= 4);
  }
  // And the one-off search too; with the fast A* it expands cells.
  core::PlanResult once;
  CHECK(route.plan_once(w.view, {10, 10}, {30, 25}, once).size() == 21);
  CHECK(once.cost_units == first.result.cost_units);
  CHECK(once.expansions <= 4);
  route.reset(false, false, w.frame);
  const auto a = route.plan(w.view, {10, 10}, {30, 25}, none, no_escape, w.pose.position, goal_m, false, 0.9F);
  CHECK(a.result.cost_units == first.result.cost_units);
  CHECK(a.result.expansions > 4);
}

TEST_CASE("parts: without rear sonars a backup retraces covered ground only; at the start, the known map's free room") {
  World w;
  w.profile.backup_distance_m = 0.3F;
  // Driven 1 m along +x to (2, 2): the way back is covered ground.
  w.trajectory = {{1.0F, 2.0F}, {2.0F, 2.0F}};
  CHECK(nav::detail::safe_backup_m(w.cycle()) == Approx(0.3F).margin(0.01F));
  // Only 0.1 m of it covered: that is as far as it backs up.
  w.trajectory = {{1.9F, 2.0F}, {2.0F, 2.0F}};
  CHECK(nav::detail::safe_backup_m(w.cycle()) == Approx(0.1F + nav::detail::kRetraceToleranceM).margin(0.03F));
  // At the start nothing is covered: the known map decides (free room behind: the full backup;
  // a wall 0.45 m behind: up to where the disc and its margin would touch it).
  w.driven_m = 0.0;
  w.trajectory.clear();
  CHECK(nav::detail::safe_backup_m(w.cycle()) == Approx(0.3F).margin(0.01F));
  w.wall_x(15);  // x in [1.5, 1.6): 0.4 m behind the centre
  CHECK(nav::detail::safe_backup_m(w.cycle()) < 0.15F);
}

TEST_CASE("parts: with rear sonars a backup goes as far as they hear free, not farther") {
  World w;
  w.profile.backup_distance_m = 0.5F;
  w.robot.sonars.count = 1;
  w.robot.sonars.present[0] = true;
  w.robot.sonars.units[0] = {-0.2F, 0.0F, core::kPi};  // one transducer looking straight back
  w.state.stamp_us = 5'000'000;
  w.state.sonar_count = 1;
  w.state.sonars[0] = {0.6F, 4'900'000, true};  // an echo 0.6 m behind the sonar
  // Free behind the body: 0.2 + 0.6 - length_rear 0.25 - the monitor's margin.
  const float expected = 0.8F - 0.25F - w.profile.monitor_margin_m;
  CHECK(nav::detail::rear_free_m(w.cycle()) == Approx(expected).margin(1e-4F));
  CHECK(nav::detail::safe_backup_m(w.cycle()) <= expected);
  CHECK(nav::detail::safe_backup_m(w.cycle()) > expected - 0.05F);
  // A reading older than kRearReadingAge says nothing: no room.
  w.state.sonars[0].stamp_us = 3'000'000;
  CHECK(nav::detail::rear_free_m(w.cycle()) == 0.0F);
  CHECK(nav::detail::safe_backup_m(w.cycle()) == 0.0F);
}

TEST_CASE("parts: a recovery backs up when there is room, turns at the start, and gives way to the plan after a contact") {
  World w;
  nav::detail::Recovery r;
  r.begin(nav::detail::RecoveryKind::no_progress, w.cycle(), 0.3F);
  CHECK(r.backing_up());
  r.begin(nav::detail::RecoveryKind::no_progress, w.cycle(), 0.05F);  // too short to be worth it
  CHECK_FALSE(r.backing_up());
  CHECK_FALSE(r.done());  // it turns
  const nav::detail::Motion turn = r.step(w.cycle());
  CHECK(turn.v_mps == 0.0F);
  CHECK(turn.w_radps > 0.0F);
  r.begin(nav::detail::RecoveryKind::contact, w.cycle(), 0.0F);  // a contact away from the start
  CHECK(r.done());
  w.driven_m = 0.0;
  r.begin(nav::detail::RecoveryKind::contact, w.cycle(), 0.0F);  // a contact at the start: turn
  CHECK_FALSE(r.done());
}

TEST_CASE("parts: a full trail keeps its newer half, oldest first, in one piece") {
  std::array<core::Vec2, 8> storage{};
  nav::detail::Trail trail;
  trail.reset(storage);
  for (int i = 0; i < 8; ++i) trail.push({static_cast<float>(i), 0.0F});
  REQUIRE(trail.positions().size() == 8);
  trail.push({8.0F, 0.0F});  // full: 4..7 stay, then 8
  const std::span<const core::Vec2> kept = trail.positions();
  REQUIRE(kept.size() == 5);
  for (std::size_t i = 0; i < kept.size(); ++i) CHECK(kept[i].x() == Approx(static_cast<float>(i + 4)));
  trail.reset(storage);
  CHECK(trail.positions().empty());
}

// The host's storage keeps the buffer sizes the controller had before it was static (its
// figures stay the same); a small map's buffers shrink to its cell count.
static_assert(nav::StorageCapacities<1024>::change_list == 1U << 16);
static_assert(nav::StorageCapacities<1024>::pending_list == 1U << 16);
static_assert(nav::StorageCapacities<1024>::sensing_list == 1U << 14);
static_assert(nav::StorageCapacities<1024>::path == 1U << 16);
static_assert(nav::StorageCapacities<1024>::trail == nav::kDefaultTrailCycles);
static_assert(nav::StorageCapacities<1024>::contacts == nav::kDefaultContactCells);
static_assert(nav::StorageCapacities<40>::path == 1600);
static_assert(nav::NavigatorStorage<40>::has_incremental_planner);

namespace {

/// A sensed map over a known room with one wall (x = 30, 3 m), a robot with one sonar at its
/// centre looking along its heading.
struct Sensing {
  Sensing() {
    w.wall_x(30);
    w.robot.sonars.count = 1;
    w.robot.sonars.present[0] = true;
    w.robot.sonars.units[0] = core::SonarMount{0.0F, 0.0F, 0.0F};
    w.state.sonar_count = 1;
    REQUIRE(sensed.reset(w.view, w.frame, w.profile.costmap_for(0.25F), w.profile));
  }
  /// Four fresh readings of `range_m` from `pose` (one echo alone is not yet evidence enough
  /// to mark); returns how many cells are occupied after.
  int read(const core::Pose2& pose, float range_m) {
    w.state.sonars[0] = hal::SonarSample{range_m, 0, true};
    for (int i = 0; i < 4; ++i) (void)sensed.sense(pose, w.state, w.robot);
    int occupied = 0;
    for (std::int32_t y = 0; y < kSide; ++y)
      for (std::int32_t x = 0; x < kSide; ++x) occupied += sensed.occupancy().state({x, y}) == core::CellState::occupied ? 1 : 0;
    return occupied;
  }
  World w;
  std::unique_ptr<nav::NavigatorStorage<kSide>> storage = std::make_unique<nav::NavigatorStorage<kSide>>();
  nav::detail::SensedMap sensed{*storage};
};

/// The range the known map alone gives to a sonar at `pose`.
float known_range(const World& w, const core::Pose2& pose) {
  core::SonarParams sonar;
  sonar.max_range_m = w.profile.sonar_max_range_m;
  return core::cast_sonar(w.view, w.frame, pose, sonar).range_m;
}

}  // namespace

TEST_CASE("parts: an echo the known map explains (a known wall seen obliquely) marks nothing; a nearer one marks") {
  Sensing s;
  // 50 degrees off the wall's normal, 0.6 m from it: the echo comes from the cone's edge, and
  // the arc at its range lies in the free space before the wall (where a goal beside the wall
  // would be covered by its inflation: issue 15, seeds 1594 and 1838).
  const core::Pose2 pose{core::Vec2{2.4F, 2.0F}, core::deg_to_rad(50.0F)};
  const float r = known_range(s.w, pose);
  REQUIRE(r > 0.5F);
  REQUIRE(r < 1.0F);
  SECTION("the wall's own echo, with the noise a sonar has") {
    for (const float noise : {-0.05F, 0.0F, 0.05F}) CHECK(s.read(pose, r + noise) == 0);
  }
  SECTION("without the known map's explanation the same echo marks the free cells before the wall") {
    s.w.profile.known_echo_tolerance_m = 0.0F;
    CHECK(s.read(pose, r) > 0);
  }
  SECTION("an echo nearer than the known wall is something the map lacks: it marks") {
    CHECK(s.read(pose, r - 0.3F) > 0);
  }
}

TEST_CASE("parts: silence (no echo: a specular face, a lost ping) clears an echoed box slowly; an echo beyond it at once") {
  Sensing s;
  const core::Pose2 pose{core::Vec2{1.0F, 2.0F}, 0.0F};
  REQUIRE(s.read(pose, 0.8F) > 0);  // a box the map lacks, 0.8 m ahead
  const core::CellXY box = s.w.frame.cell_of(core::Vec2{1.85F, 2.0F});
  REQUIRE(s.sensed.occupancy().state(box) == core::CellState::occupied);
  SECTION("as many readings without an echo as echoes marked it leave it marked") {
    (void)s.read(pose, 5.0F);
    CHECK(s.sensed.occupancy().state(box) == core::CellState::occupied);
  }
  SECTION("as strong as an echo's way, silence would have cleared it") {
    s.w.profile.no_echo_miss = s.w.profile.sonar_model.miss;
    (void)s.read(pose, 5.0F);
    CHECK(s.sensed.occupancy().state(box) != core::CellState::occupied);
  }
  SECTION("an echo from the wall behind it is evidence it has gone") {
    (void)s.read(pose, known_range(s.w, pose));
    CHECK(s.sensed.occupancy().state(box) != core::CellState::occupied);
  }
}

TEST_CASE("parts: where the robot could not pass stays marked against the sonars until a closer look forgets it") {
  Sensing s;
  const core::Vec2 at{1.5F, 2.0F};
  s.sensed.mark_stuck(at, core::Vec2{2.5F, 2.0F}, 0.25F);
  const core::CellXY ahead = s.w.frame.cell_of(at + core::Vec2{0.29F, 0.0F});
  CHECK(s.sensed.occupancy().state(ahead) == core::CellState::occupied);
  CHECK(s.sensed.costmap().at(ahead) == core::cost::lethal);
  // The sonars hear the gap free, again and again: the mark stays.
  const core::Pose2 behind{core::Vec2{1.0F, 2.0F}, 0.0F};
  for (int i = 0; i < 3; ++i) (void)s.read(behind, 5.0F);
  CHECK(s.sensed.occupancy().state(ahead) == core::CellState::occupied);
  // A recovery's forgetting keeps it too; a closer look forgets it.
  s.sensed.forget_around(at, 1.0F);
  CHECK(s.sensed.occupancy().state(ahead) == core::CellState::occupied);
  CHECK(s.sensed.forget_stuck());
  CHECK(s.sensed.occupancy().state(ahead) == core::CellState::unknown);
  CHECK_FALSE(s.sensed.forget_stuck());
  (void)s.read(behind, 5.0F);
  CHECK(s.sensed.occupancy().state(ahead) != core::CellState::occupied);
}

TEST_CASE("parts: after a recovery the progress clock starts again, the recovery count runs on") {
  nav::detail::Progress p;
  p.start(0);
  p.new_path(5.0F);
  CHECK(p.recovered() == 1);
  CHECK(p.update(5.0F, 9'000'000, 0.1F, 10.0F));
  p.restart_clock(9'000'000);                       // a recovery ended at 9 s
  CHECK(p.update(5.0F, 18'000'000, 0.1F, 10.0F));    // 18 s: only 9 s since the recovery
  CHECK_FALSE(p.update(5.0F, 19'500'000, 0.1F, 10.0F));
  CHECK(p.recovered() == 2);
}

TEST_CASE("parts: the collision monitor stops for an echo the map has not marked, moved back by its age") {
  World w;  // a free map: only the echoes can stop the robot
  w.robot.sonars.count = 1;
  w.robot.sonars.present[0] = true;
  w.robot.sonars.units[0] = {0.1F, 0.0F, 0.0F};  // one transducer looking ahead
  w.state.stamp_us = 5'000'000;
  w.state.sonar_count = 1;
  w.state.sonars[0] = {0.2F, 4'950'000, true};  // a face 0.3 m ahead of the centre, 2 cm past the margin
  const float stopped = nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps;
  CHECK(stopped < 0.1F);
  w.profile.monitor_echoes = false;
  CHECK(nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps == Approx(0.4F));
  w.profile.monitor_echoes = true;
  // Older than monitor_echo_age_s: not what is there now.
  w.state.sonars[0].stamp_us = 5'000'000 - static_cast<hal::Micros>(w.profile.monitor_echo_age_s * 1e6F) - 1;
  CHECK(nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps == Approx(0.4F));
  // Heard 0.5 s ago at 0.6 m while driving at 0.3 m/s: the face is 0.15 m nearer now.
  w.state.sonars[0] = {0.6F, 4'500'000, true};
  const float heard_standing = nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps;
  w.state.left_wheel_mps = w.state.right_wheel_mps = 0.3F;
  const float heard_driving = nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps;
  w.state.sonars[0] = {0.45F, 5'000'000, true};
  const float heard_now_nearer = nav::detail::monitored(w.cycle(), 0.4F, 0.0F).v_mps;
  CHECK(heard_driving < heard_standing);
  CHECK(heard_driving == Approx(heard_now_nearer).margin(0.01F));
}

TEST_CASE("parts: the collision monitor keeps the disc off cells the sonars have some evidence of, away from known obstacles") {
  World w;  // a free map and costmap: only the evidence can stop the robot
  core::OccupancyGrid<kSide, kSide> evidence;
  REQUIRE(evidence.reset(kSide, kSide));
  // One echo at 1.2 m from a sonar at (1.0, 2.05) looking along +x: weak evidence (one echo is
  // not enough to mark) on the cell whose square starts at x = 2.2 m, on the axis.
  core::SonarParams cone;
  cone.half_angle_rad = core::deg_to_rad(w.profile.sonar_half_angle_deg);
  cone.max_range_m = w.profile.sonar_max_range_m;
  core::CellList<64> changed;
  core::CellSpan span = changed.span();
  (void)evidence.integrate(w.frame, core::Pose2{core::Vec2{1.0F, 2.05F}, 0.0F}, core::SonarReading{1.2F, true}, cone, span);
  REQUIRE(evidence.log_odds({22, 20}) >= w.profile.monitor_suspect_log_odds);
  REQUIRE(evidence.state({22, 20}) != core::CellState::occupied);
  // Heading at them, 5 mm inside the suspect margin: stopped; with the key off: the speed wanted.
  w.pose = core::Pose2{core::Vec2{2.2F - 0.25F - w.profile.monitor_suspect_margin_m + 0.005F, 2.05F}, 0.0F};
  auto with_evidence = [&](const core::GridView& known) {
    return nav::detail::Cycle{w.profile, w.robot, w.frame, known, w.view, w.pose, w.state, w.driven_m, w.trajectory, &evidence};
  };
  CHECK(nav::detail::monitored(with_evidence(w.view), 0.3F, 0.0F).v_mps == 0.0F);
  CHECK(nav::detail::monitored(w.cycle(), 0.3F, 0.0F).v_mps == Approx(0.3F));  // no evidence given
  w.profile.monitor_suspect_log_odds = 0;
  CHECK(nav::detail::monitored(with_evidence(w.view), 0.3F, 0.0F).v_mps == Approx(0.3F));
  w.profile.monitor_suspect_log_odds = 1;
  // 5 cm farther: the disc may come that near, slowed to stop in time.
  w.pose.position.x() -= 0.05F;
  const float slowed = nav::detail::monitored(with_evidence(w.view), 0.3F, 0.0F).v_mps;
  CHECK(slowed > 0.0F);
  CHECK(slowed < 0.3F);
  // Beside a known obstacle the evidence is the map's to judge (here the costmap has nothing).
  core::Grid<kSide, kSide> known_grid;
  REQUIRE(known_grid.resize(kSide, kSide, core::cost::free_space) == core::GridStatus::ok);
  known_grid.set({23, 20}, core::cost::lethal);
  known_grid.set({23, 19}, core::cost::lethal);
  known_grid.set({23, 21}, core::cost::lethal);
  known_grid.set({23, 18}, core::cost::lethal);
  known_grid.set({23, 22}, core::cost::lethal);
  w.pose.position.x() += 0.05F;
  CHECK(nav::detail::monitored(with_evidence(known_grid.view()), 0.3F, 0.0F).v_mps == Approx(0.3F));
}

TEST_CASE("parts: inside its margin the collision monitor lets a robot it has held still creep, and stops it at the stop margin") {
  World w;
  w.wall_x(23);  // a wall whose cells' squares start at x = 2.3 m
  // 0.275 m from the wall's squares, inside the 0.28 m margin, heading 0.1 rad towards it.
  w.pose = core::Pose2{core::Vec2{2.3F - 0.275F, 2.0F}, 0.5F * core::kPi - 0.1F};
  // Not yet held still for monitor_creep_after_s: stopped inside the margin.
  CHECK(nav::detail::monitored(w.cycle(), 0.3F, 0.0F).v_mps == 0.0F);
  const float creeping = nav::detail::monitored(w.cycle(), 0.3F, 0.0F, true).v_mps;
  CHECK(creeping > 0.0F);
  CHECK(creeping <= w.profile.monitor_creep_mps);
  w.profile.monitor_creep_mps = 0.0F;  // no creeping
  CHECK(nav::detail::monitored(w.cycle(), 0.3F, 0.0F, true).v_mps == 0.0F);
  w.profile.monitor_creep_mps = 0.05F;
  // At the stop margin, heading at the wall: stopped.
  w.pose = core::Pose2{core::Vec2{2.3F - 0.25F - w.profile.monitor_stop_margin_m, 2.0F}, 0.0F};
  CHECK(nav::detail::monitored(w.cycle(), 0.3F, 0.0F, true).v_mps == 0.0F);
  // Along the wall, its clearance not falling: the speed wanted.
  w.pose.heading = 0.5F * core::kPi;
  CHECK(nav::detail::monitored(w.cycle(), 0.3F, 0.0F).v_mps == Approx(0.3F).margin(0.06F));
}

TEST_CASE("parts: look-rounds turn left, or left and right by turns (alternate_look_rounds), from the left in each run") {
  World w;
  w.profile.alternate_look_rounds = false;
  nav::detail::Recovery always_left;
  for (int i = 0; i < 3; ++i) {
    always_left.begin(nav::detail::RecoveryKind::no_path, w.cycle(), 0.0F);
    CHECK(always_left.step(w.cycle()).w_radps > 0.0F);
  }
  w.profile.alternate_look_rounds = true;
  nav::detail::Recovery r;
  auto look_round = [&] {
    r.begin(nav::detail::RecoveryKind::no_path, w.cycle(), 0.0F);
    REQUIRE_FALSE(r.done());
    return r.step(w.cycle()).w_radps;
  };
  CHECK(look_round() > 0.0F);
  CHECK(look_round() < 0.0F);
  CHECK(look_round() > 0.0F);
  // A backup that goes on to turn counts as a look-round too.
  r.begin(nav::detail::RecoveryKind::no_progress, w.cycle(), 0.3F);
  w.state.stamp_us = 60'000'000;  // past the backup's time-out: it turns next
  (void)r.step(w.cycle());
  CHECK(r.step(w.cycle()).w_radps < 0.0F);
  r.reset();
  w.state.stamp_us = 0;
  CHECK(look_round() > 0.0F);
}
