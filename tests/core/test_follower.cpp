// The pure-pursuit follower: exact single steps, and closed-loop runs of a unicycle that
// executes every command for dt, checked against the limits at every step.
#include <catch2/catch.hpp>

#include <cmath>
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "fastnav/core/follower.hpp"

using namespace fastnav::core;

namespace {

constexpr float kDt = 0.1F;
constexpr float kEps = 1e-5F;
const FollowerParams kDefaults{};

/// Grid-cell centres (10 cm cells) visited by unit steps from `start`, in the given directions.
struct CellPath {
  std::vector<Vec2> points;
  int x, y;
  CellPath(int x0, int y0) : x(x0), y(y0) { add(); }
  void add() { points.push_back(Vec2{0.1F * static_cast<float>(x) + 0.05F, 0.1F * static_cast<float>(y) + 0.05F}); }
  CellPath& go(int dx, int dy, int steps) {
    for (int i = 0; i < steps; ++i) {
      x += dx;
      y += dy;
      add();
    }
    return *this;
  }
};

struct RunSummary {
  bool arrived = false;
  int steps = 0;
  Pose2 final_pose{};
  float max_abs_cross_track = 0.0F;
  float max_v = 0.0F;
  float max_abs_w = 0.0F;
  bool limits_held = true;      // speed, turn rate and both accelerations, every step
  bool progress_monotone = true;
  bool stopped_on_arrival = false;
  bool goal_profile_held = true;  // v <= max(a dt, sqrt(2 a (distance - tolerance)))
  int rotating_steps = 0;
  bool moved_while_rotating_from_rest = false;
};

/// A unicycle that executes each command exactly for dt (midpoint heading), feeding the
/// command back as the current velocity.
RunSummary simulate(const std::vector<Vec2>& path, Pose2 pose, const FollowerParams& params = kDefaults,
                    int max_steps = 2000) {
  RunSummary s;
  PurePursuitFollower follower(params);
  Velocity current{};
  std::size_t last_progress = 0;
  bool still_at_start = true;
  const Vec2 start = pose.position;
  for (int k = 0; k < max_steps; ++k) {
    const FollowResult r = follower.step(pose, path, current, kDt);
    const Velocity& c = r.command;
    s.limits_held = s.limits_held && std::fabs(c.v_mps) <= params.max_speed_mps + kEps &&
                    std::fabs(c.w_radps) <= params.max_turn_rate_radps + kEps &&
                    std::fabs(c.v_mps - current.v_mps) <= params.max_accel_mps2 * kDt + kEps &&
                    std::fabs(c.w_radps - current.w_radps) <= params.max_rot_accel_radps2 * kDt + kEps;
    s.progress_monotone = s.progress_monotone && r.progress >= last_progress;
    last_progress = r.progress;
    s.max_v = std::max(s.max_v, c.v_mps);
    s.max_abs_w = std::max(s.max_abs_w, std::fabs(c.w_radps));
    s.max_abs_cross_track = std::max(s.max_abs_cross_track, std::fabs(r.cross_track_m));
    const float to_goal = (path.back() - pose.position).norm();
    const float a = params.max_accel_mps2;
    const float profile = std::max(a * kDt, std::sqrt(2.0F * a * std::max(to_goal - params.goal_tolerance_m, 0.0F)));
    s.goal_profile_held = s.goal_profile_held && c.v_mps <= profile + kEps;
    if (r.status == FollowStatus::rotating) {
      ++s.rotating_steps;
      if (still_at_start && c.v_mps != 0.0F) s.moved_while_rotating_from_rest = true;
    } else {
      still_at_start = false;
    }
    if (r.arrived()) {
      s.arrived = true;
      s.stopped_on_arrival = c.v_mps == 0.0F && c.w_radps == 0.0F;
      s.steps = k;
      break;
    }
    REQUIRE(r.moving());
    const float mid = pose.heading + 0.5F * c.w_radps * kDt;
    pose.position += c.v_mps * kDt * Vec2{std::cos(mid), std::sin(mid)};
    pose.heading = wrap_angle(pose.heading + c.w_radps * kDt);
    current = c;
    if (still_at_start && (pose.position - start).norm() > 0.0F) still_at_start = false;
  }
  s.final_pose = pose;
  return s;
}

Pose2 at(float x, float y, float heading_deg) { return Pose2{Vec2{x, y}, deg_to_rad(heading_deg)}; }

}  // namespace

TEST_CASE("follower: one step from rest on a straight path accelerates by a dt, straight ahead") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {3.0F, 0.0F}};
  const FollowResult r = follow_path(at(0.0F, 0.0F, 0.0F), path, 0, Velocity{}, kDt, kDefaults);
  REQUIRE(r.status == FollowStatus::following);
  CHECK(r.command.v_mps == Approx(0.03F));
  CHECK(r.command.w_radps == 0.0F);
  CHECK(r.lookahead.x() == Approx(0.45F));
  CHECK(r.lookahead.y() == 0.0F);
  CHECK(r.distance_to_goal_m == Approx(3.0F));
  CHECK(r.cross_track_m == 0.0F);
  CHECK(r.progress == 0);
}

TEST_CASE("follower: lookahead on the circle, signed cross-track, curvature from the lookahead point") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {1.0F, 0.0F}, {3.0F, 0.0F}};
  const Velocity current{0.3F, -0.3F};
  const FollowResult r = follow_path(at(0.0F, 0.1F, 0.0F), path, 0, current, kDt, kDefaults);
  REQUIRE(r.status == FollowStatus::following);
  CHECK(r.cross_track_m == Approx(0.1F));  // left of the path
  CHECK(r.distance_to_goal_m == Approx(3.0F));
  CHECK(r.lookahead.x() == Approx(std::sqrt(0.45F * 0.45F - 0.01F)));
  CHECK(r.lookahead.y() == Approx(0.0F).margin(1e-6));
  // Arc through the lookahead point: curvature 2 y / L^2, turning right (back to the path).
  const float curvature = 2.0F * -0.1F / (0.45F * 0.45F);
  CHECK(r.command.v_mps == Approx(0.33F));  // accelerating by a dt toward max speed
  CHECK(r.command.w_radps == Approx(curvature * 0.33F));

  const FollowResult right = follow_path(at(0.5F, -0.2F, 0.0F), path, 0, Velocity{0.3F, 0.0F}, kDt, kDefaults);
  CHECK(right.cross_track_m == Approx(-0.2F));
  CHECK(right.command.w_radps > 0.0F);
}

TEST_CASE("follower: the lookahead grows with speed when scaled, within its bounds") {
  FollowerParams p;
  p.lookahead_time_s = 1.0F;
  const std::vector<Vec2> path{{0.0F, 0.0F}, {5.0F, 0.0F}};
  const FollowResult slow = follow_path(at(1.0F, 0.0F, 0.0F), path, 0, Velocity{0.0F, 0.0F}, kDt, p);
  CHECK(slow.lookahead.x() == Approx(1.45F));
  const FollowResult fast = follow_path(at(1.0F, 0.0F, 0.0F), path, 0, Velocity{0.5F, 0.0F}, kDt, p);
  CHECK(fast.lookahead.x() == Approx(1.95F));
  const FollowResult capped = follow_path(at(1.0F, 0.0F, 0.0F), path, 0, Velocity{0.9F, 0.0F}, kDt, p);
  CHECK(capped.lookahead.x() == Approx(2.0F));  // max_lookahead 1.0 m
}

TEST_CASE("follower: the lookahead is the goal when the path ends inside the circle") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {0.2F, 0.0F}, {0.3F, 0.0F}};
  const FollowResult r = follow_path(at(0.0F, 0.0F, 0.0F), path, 0, Velocity{}, kDt, kDefaults);
  CHECK(r.lookahead == Vec2(0.3F, 0.0F));
}

TEST_CASE("follower: closed loop along a straight row of cell centres") {
  const CellPath path = CellPath(0, 0).go(1, 0, 30);  // 3 m east
  const RunSummary s = simulate(path.points, at(0.05F, 0.05F, 0.0F));
  CHECK(s.arrived);
  CHECK(s.stopped_on_arrival);
  CHECK(s.limits_held);
  CHECK(s.progress_monotone);
  CHECK(s.goal_profile_held);
  CHECK(s.max_abs_cross_track < 1e-4F);
  CHECK(s.max_v == Approx(0.5F));  // reaches max speed on 3 m
  CHECK((s.final_pose.position - path.points.back()).norm() <= kDefaults.goal_tolerance_m);
  CHECK(s.steps < 120);  // 3 m at <= 0.5 m/s with ramps: about 8 s
}

TEST_CASE("follower: closed loop from an offset start converges onto the straight path") {
  const CellPath path = CellPath(0, 0).go(1, 0, 40);
  const RunSummary s = simulate(path.points, at(0.05F, 0.25F, 10.0F));
  CHECK(s.arrived);
  CHECK(s.stopped_on_arrival);
  CHECK(s.limits_held);
  CHECK(s.progress_monotone);
  CHECK(s.max_abs_cross_track < 0.25F);  // never moves farther away than it started
  CHECK(std::fabs(s.final_pose.position.y() - 0.05F) < 0.05F);
}

TEST_CASE("follower: closed loop along an L-shaped staircase of cell centres") {
  // 1.5 m east, a 4-connected staircase of 8 steps (what a grid planner emits for a diagonal),
  // then 1.5 m north: every corner is a right angle.
  CellPath path(0, 0);
  path.go(1, 0, 15);
  for (int i = 0; i < 8; ++i) path.go(1, 0, 1).go(0, 1, 1);
  path.go(0, 1, 15);
  const RunSummary s = simulate(path.points, at(0.05F, 0.05F, 0.0F));
  CHECK(s.arrived);
  CHECK(s.stopped_on_arrival);
  CHECK(s.limits_held);
  CHECK(s.progress_monotone);
  CHECK(s.goal_profile_held);
  CHECK(s.max_abs_cross_track < 0.15F);  // the lookahead cuts the corners, a little
  CHECK(s.rotating_steps == 0);          // the staircase never needs a turn on the spot
  CHECK((s.final_pose.position - path.points.back()).norm() <= kDefaults.goal_tolerance_m);
}

TEST_CASE("follower: closed loop around a U-turn") {
  // 2 m east, 0.8 m north, 2 m west: a hairpin wider than the robot, narrower than two lookaheads.
  const CellPath path = CellPath(0, 0).go(1, 0, 20).go(0, 1, 8).go(-1, 0, 20);
  const RunSummary s = simulate(path.points, at(0.05F, 0.05F, 0.0F));
  CHECK(s.arrived);
  CHECK(s.stopped_on_arrival);
  CHECK(s.limits_held);
  CHECK(s.progress_monotone);
  CHECK(s.goal_profile_held);
  CHECK(s.max_abs_cross_track < 0.3F);
  CHECK(s.max_abs_w > deg_to_rad(45.0F));  // a real turn, held to v^2 x curvature <= 0.3 m/s^2
  CHECK(std::fabs(wrap_angle(s.final_pose.heading - kPi)) < deg_to_rad(30.0F));  // heading back west
}

TEST_CASE("follower: a path that starts behind the robot is turned to on the spot first") {
  const CellPath path = CellPath(0, 0).go(-1, 0, 20);  // 2 m west; the robot faces east
  const RunSummary s = simulate(path.points, at(0.05F, 0.05F, 0.0F));
  CHECK(s.rotating_steps >= 10);  // half a turn at <= 100 deg/s takes well over a second
  CHECK_FALSE(s.moved_while_rotating_from_rest);
  CHECK(s.max_abs_w == Approx(kDefaults.max_turn_rate_radps));
  CHECK(s.arrived);
  CHECK(s.stopped_on_arrival);
  CHECK(s.limits_held);
  CHECK(s.progress_monotone);

  // The first step: v stays zero, w accelerates by alpha dt toward the path (either way is
  // shortest at exactly 180 deg; facing a little left makes it a left turn).
  const FollowResult r = follow_path(at(0.05F, 0.05F, 5.0F), path.points, 0, Velocity{}, kDt, kDefaults);
  REQUIRE(r.status == FollowStatus::rotating);
  CHECK(r.command.v_mps == 0.0F);
  CHECK(r.command.w_radps == Approx(deg_to_rad(10.0F)));
}

TEST_CASE("follower: rotating while moving brakes rather than stopping dead") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {-2.0F, 0.0F}};
  const FollowResult r = follow_path(at(0.0F, 0.0F, 10.0F), path, 0, Velocity{0.4F, 0.0F}, kDt, kDefaults);
  REQUIRE(r.status == FollowStatus::rotating);
  CHECK(r.command.v_mps == Approx(0.37F));
  CHECK(r.command.w_radps == Approx(deg_to_rad(10.0F)));
}

TEST_CASE("follower: arrival stops, and stays arrived") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {1.0F, 0.0F}};
  const FollowResult near = follow_path(at(0.95F, 0.02F, 0.0F), path, 0, Velocity{0.03F, 0.0F}, kDt, kDefaults);
  CHECK(near.arrived());
  CHECK(near.command.v_mps == 0.0F);
  CHECK(near.command.w_radps == 0.0F);
  CHECK(near.distance_to_goal_m == Approx(0.05F));
  const FollowResult again = follow_path(at(0.95F, 0.02F, 0.0F), path, near.progress, Velocity{}, kDt, kDefaults);
  CHECK(again.arrived());
  // Just outside the tolerance it still creeps in.
  const FollowResult outside = follow_path(at(0.898F, 0.0F, 0.0F), path, 0, Velocity{0.03F, 0.0F}, kDt, kDefaults);
  CHECK(outside.status == FollowStatus::following);
  CHECK(outside.command.v_mps == Approx(0.03F));
}

TEST_CASE("follower: the approach speed obeys v <= sqrt(2 a d) to the tolerance edge") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {2.0F, 0.0F}};
  const float a = kDefaults.max_accel_mps2;
  const float a_dt = a * kDt;
  const float cases[][2] = {{1.0F, 0.5F}, {1.5F, 0.45F}, {1.8F, 0.22F}, {1.85F, 0.15F}};  // x, current v
  for (const auto& c : cases) {
    const float x = c[0], v0 = c[1];
    const FollowResult r = follow_path(at(x, 0.0F, 0.0F), path, 0, Velocity{v0, 0.0F}, kDt, kDefaults);
    const float d = 2.0F - x - kDefaults.goal_tolerance_m;
    const float target = std::min(0.5F, -a_dt + std::sqrt(a_dt * a_dt + 2.0F * a * d));
    INFO("x = " << x);
    CHECK(target <= std::sqrt(2.0F * a * d));
    CHECK(r.command.v_mps == Approx(std::clamp(target, v0 - a_dt, v0 + a_dt)));  // braking is accel-limited too
  }
}

TEST_CASE("follower: progress never goes back and never jumps across a fold of the path") {
  // A hairpin whose legs are 0.3 m apart: near the start, the return leg is closer to a robot
  // that drifted left, but it is 2 m ahead along the path.
  const CellPath path = CellPath(0, 0).go(1, 0, 20).go(0, 1, 3).go(-1, 0, 20);
  const FollowResult r = follow_path(at(0.5F, 0.3F, 0.0F), path.points, 0, Velocity{}, kDt, kDefaults);
  CHECK(r.progress <= 20);  // still on the first leg
  CHECK(r.cross_track_m == Approx(0.25F));
  // Back behind the stored progress: progress stays.
  const FollowResult back = follow_path(at(0.05F, 0.05F, 0.0F), path.points, 12, Velocity{}, kDt, kDefaults);
  CHECK(back.progress == 12);
  // Past the end: clamped to the last segment.
  const FollowResult clamped = follow_path(at(0.05F, 0.05F, 0.0F), path.points, 999, Velocity{}, kDt, kDefaults);
  CHECK(clamped.progress == path.points.size() - 2);
}

TEST_CASE("follower: the follower object keeps progress and resets it") {
  const CellPath path = CellPath(0, 0).go(1, 0, 30);
  PurePursuitFollower f;
  const FollowResult r = f.step(at(1.02F, 0.05F, 0.0F), path.points, Velocity{}, kDt);
  CHECK(r.progress == 9);
  CHECK(f.progress() == 9);
  f.reset();
  CHECK(f.progress() == 0);
}

TEST_CASE("follower: degenerate input stops with a status that says why") {
  const std::vector<Vec2> path{{0.0F, 0.0F}, {1.0F, 0.0F}};
  const Pose2 pose = at(0.0F, 0.0F, 0.0F);
  const Velocity moving{0.3F, 0.2F};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const auto stopped = [](const FollowResult& r) { return r.command.v_mps == 0.0F && r.command.w_radps == 0.0F; };

  const FollowResult empty = follow_path(pose, std::span<const Vec2>{}, 0, moving, kDt, kDefaults);
  CHECK(empty.status == FollowStatus::empty_path);
  CHECK(stopped(empty));

  const std::vector<Vec2> one{{2.0F, 0.0F}};
  const FollowResult single = follow_path(pose, one, 0, moving, kDt, kDefaults);
  CHECK(single.status == FollowStatus::single_point_path);
  CHECK(stopped(single));
  CHECK(single.distance_to_goal_m == Approx(2.0F));

  const FollowResult nan_pose = follow_path(at(nan, 0.0F, 0.0F), path, 0, moving, kDt, kDefaults);
  CHECK(nan_pose.status == FollowStatus::bad_pose);
  CHECK(stopped(nan_pose));
  CHECK(follow_path(Pose2{Vec2{0.0F, 0.0F}, inf}, path, 0, moving, kDt, kDefaults).status == FollowStatus::bad_pose);

  for (const float dt : {0.0F, -0.1F, nan, inf}) {
    const FollowResult r = follow_path(pose, path, 0, moving, dt, kDefaults);
    CHECK(r.status == FollowStatus::bad_dt);
    CHECK(stopped(r));
  }
  CHECK(follow_path(pose, path, 0, Velocity{nan, 0.0F}, kDt, kDefaults).status == FollowStatus::bad_velocity);

  const std::vector<Vec2> broken{{0.0F, 0.0F}, {nan, 1.0F}, {1.0F, 1.0F}};
  const FollowResult bad_path = follow_path(pose, broken, 0, moving, kDt, kDefaults);
  CHECK(bad_path.status == FollowStatus::bad_path);
  CHECK(stopped(bad_path));

  FollowerParams p;
  p.max_accel_mps2 = 0.0F;
  CHECK_FALSE(valid(p));
  const FollowResult bad_params = follow_path(pose, path, 3, moving, kDt, p);
  CHECK(bad_params.status == FollowStatus::bad_params);
  CHECK(bad_params.progress == 3);  // a stop never loses the caller's progress
  CHECK(stopped(bad_params));
  CHECK(valid(kDefaults));

  // Duplicate waypoints (a zero-length segment) are harmless.
  const std::vector<Vec2> dup{{0.0F, 0.0F}, {0.0F, 0.0F}, {1.0F, 0.0F}};
  CHECK(follow_path(pose, dup, 0, Velocity{}, kDt, kDefaults).status == FollowStatus::following);

  for (unsigned s = 0; s <= static_cast<unsigned>(FollowStatus::bad_params); ++s) {
    CHECK(std::string(to_string(static_cast<FollowStatus>(s))) != "unknown");
  }
}
