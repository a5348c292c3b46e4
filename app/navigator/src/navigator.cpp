#include "fastnav/navigator/navigator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "control.hpp"
#include "fastnav/core/costmap.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/core/replanner.hpp"
#include "fastnav/core/sonar.hpp"
#include "fastnav/core/swept_disc.hpp"
#include "escape.hpp"
#include "planners.hpp"

namespace fastnav::nav {

const char* to_string(NavState s) noexcept {
  switch (s) {
    case NavState::idle: return "idle";
    case NavState::plan: return "plan";
    case NavState::follow: return "follow";
    case NavState::replan: return "replan";
    case NavState::recover: return "recover";
    case NavState::arrived: return "arrived";
    case NavState::unreachable: return "unreachable";
    case NavState::fault: return "fault";
  }
  return "?";
}

namespace {

constexpr std::int32_t kMaxSide = 1024;
constexpr hal::Micros kPollWait = 250 * hal::kMicrosPerMilli;  // 2.5 SIP periods
constexpr float kRetraceToleranceM = 0.03F;  // a backup keeps this close to where the robot has been
constexpr float kStartMoveM = 0.05F;         // until the robot has driven this far, it is starting
constexpr float kMinBackupM = 0.1F;          // a shorter backup is not worth it
constexpr std::size_t kMaxDoubtZones = 8;    // places a closer look forgets along the known way
constexpr float kNoRange = 1e30F;            // in_doubt() for a place, not an echo
constexpr float kRecoveryTurnRate = core::deg_to_rad(60.0F);
constexpr hal::Micros kRearReadingAge = 1 * hal::kMicrosPerSecond;  // a rear reading older than this says nothing

using Clock = std::chrono::steady_clock;
double micros_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// `pose` in the frame of `origin` (both in the same frame): origin^-1 * pose.
core::Pose2 relative_to(const core::Pose2& origin, const core::Pose2& pose) {
  const core::Vec2 d = pose.position - origin.position;
  const float c = std::cos(origin.heading), s = std::sin(origin.heading);
  return core::Pose2{core::Vec2{c * d.x() + s * d.y(), -s * d.x() + c * d.y()},
                     core::wrap_angle(pose.heading - origin.heading)};
}

enum class RecoveryStep : std::uint8_t { backup, rotate, done };
enum class RecoveryKind : std::uint8_t { contact, no_progress, no_path };

}  // namespace

/// The maps are large (1024 x 1024 cells), so they live on the heap, once per navigator.
struct Maps {
  core::OccupancyGrid<kMaxSide, kMaxSide> occupancy;
  core::Costmap<kMaxSide, kMaxSide> costmap;
  core::CellList<1U << 14> occupancy_changes;
  core::CellList<1U << 16> cost_changes;
  core::CellList<1U << 16> pending;  ///< cost changes since the last plan (for D* Lite)
  core::PathBuffer<1U << 16> path;
};

class NavigatorImpl {
 public:
  explicit NavigatorImpl(hal::RobotBase& robot)
      : robot_(robot), maps_(std::make_unique<Maps>()), planners_(std::make_unique<detail::Planners>()) {}

  std::string start(const NavigatorSetup& setup);
  NavState step();

  hal::RobotBase& robot_;
  std::unique_ptr<Maps> maps_;
  std::unique_ptr<detail::Planners> planners_;
  core::Replanner* replanner_ = nullptr;
  NavigatorSetup setup_{};
  core::RobotDescription robot_model_{};  ///< the robot's body, ring and limits, from the base
  std::unique_ptr<detail::Control> control_;
  NavReport report_{};
  core::CellXY goal_cell_{};
  core::Pose2 pose_{};
  hal::RobotState state_{};
  core::CellSpan pending_{};
  std::vector<core::Vec2> path_m_;
  hal::Micros first_stamp_ = -1, last_stamp_ = -1, last_plan_us_ = 0;
  core::Pose2 odometry_origin_{};  ///< the odometry when the run started (a robot's counters need not be 0)
  Clock::time_point last_ok_poll_{};
  // progress and recovery
  float best_distance_ = 1e30F;
  hal::Micros best_distance_at_ = 0;
  int recoveries_since_progress_ = 0;
  RecoveryStep recovery_step_ = RecoveryStep::done;
  RecoveryKind recovery_kind_ = RecoveryKind::no_progress;
  core::Pose2 recovery_from_{};
  float turned_ = 0.0F, last_heading_ = 0.0F;
  hal::Micros recovery_step_since_ = 0;
  float backup_m_ = 0.0F;  ///< how far this recovery backs up: at most what safe_backup_m() allows
  bool no_path_recovered_ = false;
  std::vector<core::CellXY> kept_path_;
  std::vector<core::CellXY> contacts_;  ///< cells a bumper found occupied
  int look_closer_count_ = 0;
  /// Where a closer look forgot what was sensed: there only near echoes may mark again, so a
  /// far, oblique echo (a door frame seen from across the room) cannot close the way before
  /// the robot has come to look. At most kMaxDoubtZones places along the way, and the goal.
  struct DoubtZone {
    core::Vec2 centre;
    float radius_m;
  };
  std::vector<DoubtZone> doubt_zones_;
  std::unique_ptr<core::Costmap<kMaxSide, kMaxSide>> known_costmap_;  ///< the map alone, inflated
  NavState ending_ = NavState::idle;    ///< a terminal state waiting for the robot to stop
  hal::Micros ending_since_ = 0;

 private:
  void sense();
  /// Folds occupancy changes into the costmap and keeps the cost changes for the next plan
  /// (D* Lite repairs from them); returns them. O(changes * inflation area).
  core::CellSpan fold(const core::CellSpan& occupancy_changes);
  void mark_contact();
  void plan(bool periodic);
  void follow();
  void start_recovery(RecoveryKind kind, const char* why);
  bool look_closer(core::CellXY start);
  void forget_around(const core::Vec2& centre, float radius_m);
  /// An echo at `point` from `range_m` away falls in a doubt zone and is too far to mark there.
  bool in_doubt(const core::Vec2& point, float range_m) const;
  void recover();
  /// How far the robot may back up: along its heading's reverse while every point stays off
  /// untraversable cells and, with rear sonars, within what they hear free, without them
  /// within kRetraceToleranceM of its trajectory; at most the profile's backup distance.
  /// O(samples x trajectory length).
  float safe_backup_m() const;
  /// How far the rear sonars' current readings leave the body free to back up (0 when none
  /// has reported lately). O(ring).
  float rear_free_m() const;
  /// Whether the known map has no wall within the robot's radius plus the monitor's margin of
  /// `at`. O((r / resolution)^2).
  bool known_disc_free(const core::Vec2& at) const;
  struct Motion {
    float v_mps, w_radps;
  };
  /// (v, w) as the collision monitor lets it through (when the profile has it on): the speed
  /// capped so the disc stops before any lethal cell on its arc, the turn kept unless it
  /// swings the present motion into one. O(arc samples x window cells).
  Motion monitored(float v, float w) const;
  void finish(NavState s, std::string reason);
  core::CostmapParams costmap_params() const { return setup_.profile.costmap_for(robot_model_.body.radius_m); }
  bool path_blocked() const;
  bool changes_touch_path(const core::CellSpan& changes) const;
  std::uint64_t remaining_cost() const;
  float distance_to_goal() const { return (setup_.goal - pose_.position).norm(); }
  hal::Micros now() const { return state_.stamp_us; }
  void command(float v, float w) { (void)robot_.set_velocity(v, w); }
  void trace(const char* format, ...) __attribute__((format(printf, 2, 3)));
  std::size_t nearest_path_index() const;
  std::size_t path_index_ = 0;  ///< nearest_path_index() for this cycle's pose (once per cycle)
};

void NavigatorImpl::trace(const char* format, ...) {
  if (!setup_.trace) return;
  char line[256];
  const int n = std::snprintf(line, sizeof line, "t=%7.2f (%5.2f, %5.2f) ", report_.time_s,
                              static_cast<double>(pose_.position.x()), static_cast<double>(pose_.position.y()));
  va_list args;
  va_start(args, format);
  std::vsnprintf(line + n, sizeof line - static_cast<std::size_t>(n), format, args);
  va_end(args);
  setup_.trace(line);
}

std::string NavigatorImpl::start(const NavigatorSetup& setup) {
  if (setup.known_map == nullptr) return "no map given";
  const core::GridView& map = *setup.known_map;
  if (map.width > kMaxSide || map.height > kMaxSide)
    return "map of " + std::to_string(map.width) + " x " + std::to_string(map.height) + " cells is over the controller's " +
           std::to_string(kMaxSide) + " x " + std::to_string(kMaxSide);
  setup_ = setup;
  robot_model_ = robot_.description();
  if (!(robot_model_.body.radius_m > 0.0F) || !(robot_model_.body.wheel_track_m > 0.0F))
    return "the robot's description has no body (radius and wheel track)";
  const ProfileClamps clamped = clamp_to_robot(setup_.profile, robot_model_.limits);
  const core::CellXY s = setup.frame.cell_of(setup.start.position);
  goal_cell_ = setup.frame.cell_of(setup.goal);
  auto inside = [&](core::CellXY c) { return c.x >= 0 && c.y >= 0 && c.x < map.width && c.y < map.height; };
  if (!inside(s)) return "the start is outside the map";
  if (!inside(goal_cell_)) return "the goal is outside the map";
  maps_->occupancy.reset(map.width, map.height);
  maps_->occupancy.set_model(setup_.profile.sonar_model);
  if (maps_->costmap.reset(map, setup.frame, costmap_params()) != core::CostmapStatus::ok)
    return "the costmap cannot take this map and profile (an inflation radius below the inscribed one?)";
  replanner_ = setup_.profile.incremental_planner ? planners_->incremental() : planners_->from_scratch();
  control_ = std::make_unique<detail::Control>(setup_.profile, robot_model_);
  report_ = NavReport{};
  report_.profile_clamped = clamped;
  for (std::uint8_t i = 0; i < clamped.count && setup_.trace; ++i) trace("profile clamped: %s", to_string(clamped.items[i]).c_str());
  report_.state = NavState::plan;
  pending_ = maps_->pending.span();
  pending_.overflow = true;  // the first plan starts from scratch
  first_stamp_ = last_stamp_ = -1;
  best_distance_ = 1e30F;
  recoveries_since_progress_ = 0;
  no_path_recovered_ = false;
  contacts_.clear();
  look_closer_count_ = 0;
  doubt_zones_.clear();
  known_costmap_.reset();
  ending_ = NavState::idle;
  last_ok_poll_ = Clock::now();
  (void)robot_.enable_motors(true);
  return {};
}

void NavigatorImpl::finish(NavState s, std::string reason) {
  (void)robot_.stop();
  report_.reason = std::move(reason);
  if (s == NavState::fault) {
    trace("%s %s", to_string(s), report_.reason.c_str());
    report_.state = s;
    return;
  }
  // Arrived or unreachable: the run ends once the robot stands still.
  ending_ = s;
  ending_since_ = now();
}

core::CellSpan NavigatorImpl::fold(const core::CellSpan& occupancy_changes) {
  core::CellSpan costs = maps_->cost_changes.span();
  if (occupancy_changes.size == 0 && !occupancy_changes.overflow) return costs;
  maps_->costmap.update(maps_->occupancy, occupancy_changes, costs);
  for (std::uint32_t i = 0; i < costs.size; ++i) pending_.push(costs.data[i]);
  if (costs.overflow) pending_.overflow = true;
  return costs;
}

void NavigatorImpl::sense() {
  const Profile& p = setup_.profile;
  core::SonarParams sonar;
  sonar.max_range_m = p.sonar_max_range_m;
  core::CellSpan occ = maps_->occupancy_changes.span();
  const core::SonarRing& ring = robot_model_.sonars;
  const std::size_t n = std::min<std::size_t>(state_.sonar_count, ring.count);
  for (std::size_t i = 0; i < n; ++i) {
    const hal::SonarSample& sample = state_.sonars[i];
    if (!sample.fresh || !ring.present[i]) continue;
    const core::Pose2 sensor = core::compose(pose_, ring.units[i].pose());
    core::SonarReading reading{sample.range_m, sample.range_m < p.sonar_max_range_m - 0.05F};
    core::SonarParams cone = sonar;
    if (reading.echo) {
      const core::Vec2 point = sensor.position + sample.range_m * core::direction(sensor.heading);
      // Beyond the decision distance an echo is not acted on: it only clears the way to it
      // (a no-echo reading whose range ends just before the echo).
      if ((point - pose_.position).norm() > robot_model_.body.radius_m + p.decision_distance_m || in_doubt(point, sample.range_m)) {
        reading.echo = false;
        cone.max_range_m = std::max(0.0F, sample.range_m - setup_.frame.resolution_m);
      }
    }
    core::InverseSonarModel model = p.sonar_model;
    if (reading.echo && sample.range_m < p.near_echo_m) model.hit_fraction = p.near_hit_fraction;
    maps_->occupancy.set_model(model);
    maps_->occupancy.integrate(setup_.frame, sensor, reading, cone, occ);
  }
  // Where the robot stands is free by definition: an echo inside its own footprint (a sonar
  // too close to a wall to measure, a cone that grazes the body) must not close its start.
  // Cells whose centre lies under the body: what the robot touches has its face outside it.
  // (A bumper's contact cells lie beyond the body's edge: untouched.)
  maps_->occupancy.forget_disc(setup_.frame, pose_.position, robot_model_.body.radius_m, occ);
  const core::CellSpan costs = fold(occ);
  if (costs.size > 0 && (report_.state == NavState::follow) && (path_blocked() || changes_touch_path(costs)))
    report_.state = NavState::replan;
}

void NavigatorImpl::mark_contact() {
  // The contact lies on the bumper side, at the robot's edge: mark the cells there.
  core::CellSpan occ = maps_->occupancy_changes.span();
  const bool front = state_.front_bumpers != 0 || (state_.rear_bumpers == 0 && state_.left_wheel_mps + state_.right_wheel_mps >= 0.0F);
  // The bumper ring spans +-90 degrees; mark the arc in front of the pressed side, one cell
  // deep past the robot's edge (the obstacle's face).
  for (int k = -4; k <= 4; ++k) {
    const float a = pose_.heading + (front ? 0.0F : core::kPi) + core::deg_to_rad(15.0F * static_cast<float>(k));
    for (const float depth : {0.04F, 0.12F}) {
      const core::Vec2 at = pose_.position + (robot_model_.body.radius_m + depth) * core::direction(a);
      const core::CellXY c = setup_.frame.cell_of(at);
      maps_->occupancy.mark_occupied(c, occ);
      contacts_.push_back(c);
    }
  }
  (void)fold(occ);
}

bool NavigatorImpl::path_blocked() const {
  const core::GridView view = maps_->costmap.view();
  const std::size_t from = path_index_;
  for (std::uint32_t i = static_cast<std::uint32_t>(from) + 1; i < maps_->path.size; ++i) {
    const core::Cost c = view.at(maps_->path.cells[i]);
    if (c == core::cost::lethal || c == core::cost::inscribed) return true;
  }
  return false;
}

bool NavigatorImpl::changes_touch_path(const core::CellSpan& changes) const {
  if (changes.overflow) return true;
  const float r_cells = setup_.profile.corridor_m / setup_.frame.resolution_m;
  const std::size_t from = path_index_;
  for (std::uint32_t k = 0; k < changes.size; ++k) {
    const core::CellXY c = changes.data[k];
    for (std::uint32_t i = static_cast<std::uint32_t>(from); i < maps_->path.size; ++i) {
      const core::CellXY p = maps_->path.cells[i];
      const float dx = static_cast<float>(p.x - c.x), dy = static_cast<float>(p.y - c.y);
      if (dx * dx + dy * dy <= r_cells * r_cells) return true;
    }
  }
  return false;
}

std::size_t NavigatorImpl::nearest_path_index() const {
  std::size_t best = 0;
  float best_d = 1e30F;
  for (std::uint32_t i = 0; i < maps_->path.size; ++i) {
    const float d = (setup_.frame.center_of(maps_->path.cells[i]) - pose_.position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::uint64_t NavigatorImpl::remaining_cost() const {
  const core::GridView view = maps_->costmap.view();
  std::uint64_t units = 0;
  for (std::uint32_t i = static_cast<std::uint32_t>(path_index_) + 1; i < maps_->path.size; ++i) {
    const core::CellXY a = maps_->path.cells[i - 1], b = maps_->path.cells[i];
    const std::uint32_t base = (a.x != b.x && a.y != b.y) ? core::step::diagonal : core::step::straight;
    const std::uint32_t e = core::step::enter_cost(base, view.at(b), core::cost::free_space);
    if (e == core::step::blocked) return UINT64_MAX;
    units += e;
  }
  return units;
}

void NavigatorImpl::plan(bool periodic) {
  core::CellXY start = setup_.frame.cell_of(pose_.position);
  const core::GridView view = maps_->costmap.view();
  detail::Escape escape;
  if (view.at(start) >= core::cost::inscribed) {
    // The robot stands in the inflated zone (at a dock, beside a wall or a box it just sensed):
    // plan from the nearest cell below the inscribed cost it can reach from where it stands,
    // through cells of any cost but lethal ones it does not cover; the follower drives that
    // way out first (escape.hpp).
    const float res = setup_.frame.resolution_m;
    const float inscribed = costmap_params().inscribed_radius_m;
    escape = detail::find_escape(view, start, robot_model_.body.radius_m / res,
                                 static_cast<std::int32_t>(std::ceil(inscribed / res)) + 3);
    if (escape.found) {
      trace("start in the inflated zone: the way out to (%d,%d) is %u cells", escape.exit.x, escape.exit.y, escape.size);
      start = escape.exit;
    }
  }
  core::PlanOptions options;
  options.unknown_as = core::cost::free_space;
  core::PathSpan span{maps_->path.cells.data(), static_cast<std::uint32_t>(maps_->path.cells.size()), 0};
  // A periodic replan must not lose the current path if the new one is not adopted.
  std::vector<core::CellXY>& keep = kept_path_;
  const bool had_path = maps_->path.size > 0;
  const std::uint64_t current_cost = had_path ? remaining_cost() : UINT64_MAX;
  if (periodic) keep.assign(maps_->path.cells.begin(), maps_->path.cells.begin() + maps_->path.size);
  const auto t0 = Clock::now();
  const core::PlanResult r = replanner_->replan(view, start, goal_cell_, pending_, options, span);
  report_.replan_us.push_back(micros_since(t0));
  report_.replan_expansions.push_back(r.expansions);
  trace("plan%s from (%d,%d): %s, cost %.1f cells, %u expansions", periodic ? " (periodic)" : "", start.x, start.y,
        core::to_string(r.status), r.cost(), r.expansions);
  pending_ = maps_->pending.span();
  last_plan_us_ = now();
  if (r.status != core::PlanStatus::found) {
    maps_->path.size = 0;
    if (r.status == core::PlanStatus::no_path || r.status == core::PlanStatus::start_blocked ||
        r.status == core::PlanStatus::goal_blocked) {
      if (!no_path_recovered_) {
        start_recovery(RecoveryKind::no_path, "no path");
        return;
      }
      if (look_closer(start)) return;
      finish(NavState::unreachable, std::string("no path to the goal in the sensed map (") + core::to_string(r.status) +
                                        ") after clearing, re-sensing and " + std::to_string(look_closer_count_) +
                                        " closer looks where only sensed obstacles block the way");
      return;
    }
    finish(NavState::fault, std::string("planner: ") + core::to_string(r.status));
    return;
  }
  if (periodic && had_path && static_cast<double>(r.cost_units) >= static_cast<double>(setup_.profile.replan_keep_fraction) * static_cast<double>(current_cost)) {
    std::copy(keep.begin(), keep.end(), maps_->path.cells.begin());  // keep the route we are on
    maps_->path.size = static_cast<std::uint32_t>(keep.size());
    report_.state = NavState::follow;
    return;
  }
  maps_->path.size = span.size;
  path_index_ = 0;
  path_m_.clear();
  path_m_.push_back(pose_.position);
  for (std::uint32_t i = 0; escape.found && i + 1 < escape.size; ++i) path_m_.push_back(setup_.frame.center_of(escape.way[i]));
  if (escape.found) path_m_.push_back(setup_.frame.center_of(escape.exit));
  for (std::uint32_t i = 1; i < span.size; ++i) path_m_.push_back(setup_.frame.center_of(maps_->path.cells[i]));
  if (span.size <= 1) path_m_.push_back(setup_.goal);
  else path_m_.back() = setup_.goal;
  if (!report_.paths.empty()) ++report_.replans;
  report_.paths.push_back(path_m_);
  control_->reset_path();
  best_distance_ = 0.0F;  // set to the new path's length
  for (std::size_t i = 1; i < path_m_.size(); ++i) best_distance_ += (path_m_[i] - path_m_[i - 1]).norm();
  no_path_recovered_ = false;
  report_.state = NavState::follow;
}

void NavigatorImpl::forget_around(const core::Vec2& centre, float radius_m) {
  core::CellSpan occ = maps_->occupancy_changes.span();
  maps_->occupancy.forget_disc(setup_.frame, centre, radius_m, occ);
  // What a bumper touched is no sonar's guess: it stays.
  for (const core::CellXY c : contacts_) maps_->occupancy.mark_occupied(c, occ);
  (void)fold(occ);
}

bool NavigatorImpl::in_doubt(const core::Vec2& point, float range_m) const {
  if (range_m <= setup_.profile.closer_look_range_m) return false;
  return std::any_of(doubt_zones_.begin(), doubt_zones_.end(), [&](const DoubtZone& z) {
    return (point - z.centre).squaredNorm() <= z.radius_m * z.radius_m;
  });
}

// No path in the sensed map. If the known map alone has one, only sensed obstacles block it,
// and a sonar map can close a way the world leaves open: forget what was sensed at every place
// that blocks the way (and at the goal, if that is blocked), where only near echoes may mark
// again, then drive there and look. A bounded number of times: a real wall is sensed again
// each time, and then the goal is reported unreachable.
bool NavigatorImpl::look_closer(core::CellXY start) {
  if (look_closer_count_ >= setup_.profile.max_closer_looks) return false;
  if (!known_costmap_) {
    known_costmap_ = std::make_unique<core::Costmap<kMaxSide, kMaxSide>>();
    if (known_costmap_->reset(*setup_.known_map, setup_.frame, costmap_params()) != core::CostmapStatus::ok) return false;
  }
  core::PlanOptions options;
  options.unknown_as = core::cost::free_space;
  core::PathSpan span{maps_->path.cells.data(), static_cast<std::uint32_t>(maps_->path.cells.size()), 0};
  const core::PlanResult r = planners_->astar().plan(known_costmap_->view(), start, goal_cell_, options, span);
  maps_->path.size = 0;
  if (r.status != core::PlanStatus::found) return false;  // the known map itself has no way
  const core::GridView sensed = maps_->costmap.view();
  bool cleared = false;
  doubt_zones_.clear();
  const float radius = setup_.profile.clear_radius_m;
  for (std::uint32_t i = 0; i < span.size && doubt_zones_.size() < kMaxDoubtZones; ++i) {
    const core::Vec2 at = setup_.frame.center_of(span.data[i]);
    if (sensed.at(span.data[i]) < core::cost::inscribed || in_doubt(at, kNoRange)) continue;
    forget_around(at, radius);
    doubt_zones_.push_back({at, radius});
    cleared = true;
  }
  if (sensed.at(goal_cell_) >= core::cost::inscribed) {
    forget_around(setup_.goal, setup_.profile.clear_radius_m);
    doubt_zones_.push_back({setup_.goal, setup_.profile.clear_radius_m});
    cleared = true;
  }
  if (!cleared) return false;
  ++look_closer_count_;
  ++report_.recoveries;
  trace("look closer (%d): only sensed obstacles block the known map's way", look_closer_count_);
  no_path_recovered_ = false;  // the next no-path starts with a fresh look round
  report_.state = NavState::replan;
  return true;
}

void NavigatorImpl::start_recovery(RecoveryKind kind, const char* why) {
  ++report_.recoveries;
  if (++recoveries_since_progress_ > setup_.profile.max_recoveries) {
    finish(NavState::unreachable, std::string("boxed in: ") + std::to_string(setup_.profile.max_recoveries) +
                                      " recoveries without progress (last: " + why + ")");
    return;
  }
  trace("recover: %s (%d since progress)", why, recoveries_since_progress_);
  recovery_kind_ = kind;
  recovery_from_ = pose_;
  // Without rear sonars the robot backs up only over ground it has just covered.
  backup_m_ = kind == RecoveryKind::no_path ? 0.0F : safe_backup_m();
  if (backup_m_ >= kMinBackupM) {
    trace("recover: back up %.2f m over %s", static_cast<double>(backup_m_),
          robot_model_.sonars.has_rear() ? "ground the rear sonars see free" : "covered ground");
    recovery_step_ = RecoveryStep::backup;
  } else {
    // A contact with no room to back up into at the start (at a dock, facing a wall): turn in
    // place and look round (the disc turns within its own footprint), then plan again. Later
    // on, the contact's cells are marked and the plan goes round them.
    const bool at_start = report_.path_length_m < static_cast<double>(kStartMoveM);
    recovery_step_ = kind == RecoveryKind::contact && !at_start ? RecoveryStep::done : RecoveryStep::rotate;
  }
  recovery_step_since_ = now();
  turned_ = 0.0F;
  last_heading_ = pose_.heading;
  if (kind == RecoveryKind::contact) mark_contact();
  if (kind != RecoveryKind::contact) {
    // Forget what was sensed nearby, then look again: a false echo must not wall us in.
    forget_around(pose_.position, setup_.profile.clear_radius_m);
  }
  if (kind == RecoveryKind::no_path) no_path_recovered_ = true;
  report_.state = NavState::recover;
}

float NavigatorImpl::rear_free_m() const {
  const core::SonarRing& ring = robot_model_.sonars;
  const core::RobotBody& body = robot_model_.body;
  const float half_width = 0.5F * body.width_m + setup_.profile.monitor_margin_m;
  float free = setup_.profile.sonar_max_range_m;
  bool heard = false;
  for (std::size_t i = 0; i < ring.count && i < state_.sonar_count; ++i) {
    const core::SonarMount& m = ring.units[i];
    const hal::SonarSample& s = state_.sonars[i];
    if (!ring.present[i] || std::fabs(m.heading_rad) <= core::deg_to_rad(91.0F)) continue;
    if (s.stamp_us < 0 || now() - s.stamp_us > kRearReadingAge) continue;
    heard = true;
    if (!(s.range_m < setup_.profile.sonar_max_range_m - 0.05F)) continue;  // nothing heard
    // An echo in the corridor the body sweeps backing up limits the way back.
    const core::Vec2 p = core::apply(m.pose(), core::Vec2{s.range_m, 0.0F});
    if (std::fabs(p.y()) <= half_width && p.x() < 0.0F)
      free = std::min(free, -p.x() - body.length_rear_m - setup_.profile.monitor_margin_m);
  }
  return heard ? std::max(0.0F, free) : 0.0F;
}

bool NavigatorImpl::known_disc_free(const core::Vec2& at) const {
  const core::GridFrame& f = setup_.frame;
  const float r = robot_model_.body.radius_m + setup_.profile.monitor_margin_m;
  const core::CellXY lo = f.cell_of(at - core::Vec2{r, r}), hi = f.cell_of(at + core::Vec2{r, r});
  for (std::int32_t y = lo.y; y <= hi.y; ++y)
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const core::Vec2 c = f.center_of({x, y});
      const core::Vec2 near{std::clamp(at.x(), c.x() - 0.5F * f.resolution_m, c.x() + 0.5F * f.resolution_m),
                            std::clamp(at.y(), c.y() - 0.5F * f.resolution_m, c.y() + 0.5F * f.resolution_m)};
      if ((near - at).norm() <= r && setup_.known_map->at({x, y}) == core::cost::lethal) return false;
    }
  return true;
}

float NavigatorImpl::safe_backup_m() const {
  const core::Vec2 back = -core::direction(pose_.heading);
  const core::GridView view = maps_->costmap.view();
  const float step = setup_.frame.resolution_m * 0.5F;
  // With rear sonars, what they hear now bounds the way back (whatever the decision distance
  // let into the map); without, only ground the robot has just covered is known to be free.
  const bool rear_seen = robot_model_.sonars.has_rear();
  const float rear_free = rear_seen ? rear_free_m() : 0.0F;
  // At the start there is no covered ground: the known map's free room is what there is.
  const bool at_start = report_.path_length_m < static_cast<double>(kStartMoveM);
  float safe = 0.0F;
  for (float d = step; d <= setup_.profile.backup_distance_m + 1e-4F; d += step) {
    const core::Vec2 at = pose_.position + d * back;
    if (view.at(setup_.frame.cell_of(at)) >= core::cost::inscribed) break;
    if (rear_seen) {
      if (d > rear_free) break;
      safe = d;
      continue;
    }
    if (at_start) {
      if (!known_disc_free(at)) break;
      safe = d;
      continue;
    }
    bool travelled = false;
    for (std::size_t i = 1; i < report_.trajectory.size() && !travelled; ++i)
      travelled = (core::closest_on_segment(report_.trajectory[i - 1], report_.trajectory[i], at) - at).norm() <= kRetraceToleranceM;
    if (!travelled) break;
    safe = d;
  }
  return safe;
}

NavigatorImpl::Motion NavigatorImpl::monitored(float v, float w) const {
  const Profile& p = setup_.profile;
  if (!p.collision_monitor) return {v, w};
  core::SweptDiscParams params;
  params.robot_radius_m = robot_model_.body.radius_m;
  params.margin_m = p.monitor_margin_m;
  params.decel_mps2 = p.accel_mps2;
  // The wheels still carry the speed they have: a new turn rate swings that motion, so the
  // arc is checked at the larger of the wanted and the present speed.
  const float v_now = 0.5F * (state_.left_wheel_mps + state_.right_wheel_mps);
  const float v_check = std::fabs(v_now) > std::fabs(v) ? v_now : v;
  const core::GridView view = maps_->costmap.view();
  auto free_with = [&](float turn) { return core::free_travel_m(view, setup_.frame, pose_, v_check, turn, params); };
  Motion out{v, w};
  float free = free_with(w);
  // Braking from the present speed needs this much room: if the wanted turn leaves less, keep
  // the turn that leaves the most (straight on, or the present turn rate).
  const float braking = std::fabs(v_now) * params.latency_s + v_now * v_now / (2.0F * params.decel_mps2);
  if (free < braking + params.step_m) {
    const float w_now = state_.turn_rate_radps;
    for (const float turn : {w_now, 0.0F, 0.5F * w}) {
      const float f = free_with(turn);
      if (f > free) {
        free = f;
        out.w_radps = turn;
      }
    }
  }
  const float cap = core::stoppable_speed(free, params);
  out.v_mps = v >= 0.0F ? std::min(v, cap) : std::max(v, -cap);
  return out;
}

void NavigatorImpl::recover() {
  const Profile& p = setup_.profile;
  const float elapsed = static_cast<float>(now() - recovery_step_since_) / 1e6F;
  switch (recovery_step_) {
    case RecoveryStep::backup: {
      const float backed = (pose_.position - recovery_from_.position).norm();
      if (backed >= backup_m_ || state_.rear_bumpers != 0 || elapsed > 2.0F * backup_m_ / p.backup_speed_mps + 1.0F) {
        command(0.0F, 0.0F);
        recovery_step_ = recovery_kind_ == RecoveryKind::contact ? RecoveryStep::done : RecoveryStep::rotate;
        recovery_step_since_ = now();
        turned_ = 0.0F;
        last_heading_ = pose_.heading;
      } else {
        const Motion m = monitored(-p.backup_speed_mps, 0.0F);
        command(m.v_mps, m.w_radps);
      }
      break;
    }
    case RecoveryStep::rotate: {
      turned_ += std::fabs(core::wrap_angle(pose_.heading - last_heading_));
      last_heading_ = pose_.heading;
      const float goal = core::deg_to_rad(p.recovery_rotate_deg);
      if (turned_ >= goal || elapsed > goal / kRecoveryTurnRate * 2.0F + 2.0F) {
        command(0.0F, 0.0F);
        recovery_step_ = RecoveryStep::done;
      } else {
        command(0.0F, kRecoveryTurnRate);
      }
      break;
    }
    case RecoveryStep::done:
      break;
  }
  if (recovery_step_ == RecoveryStep::done) {
    maps_->path.size = 0;
    report_.state = NavState::replan;
  }
}

void NavigatorImpl::follow() {
  const Profile& p = setup_.profile;
  if (state_.left_stall || state_.right_stall || state_.front_bumpers != 0) {
    start_recovery(RecoveryKind::contact, "stalled against an obstacle");
    return;
  }
  const bool starting = report_.path_length_m < static_cast<double>(kStartMoveM);
  const detail::Command wanted = control_->follow(pose_, path_m_, state_, 0.1F, starting);
  if (wanted.arrived) {
    finish(NavState::arrived, {});
    return;
  }
  // Progress is measured along the path being followed, so a long way round counts; a new
  // path sets the mark to its own length without resetting the clock.
  const float d = distance_to_goal();
  const float along = wanted.path_distance_m;
  if (along < best_distance_ - p.progress_m) {
    best_distance_ = along;
    best_distance_at_ = now();
    recoveries_since_progress_ = 0;
  } else if (static_cast<float>(now() - best_distance_at_) / 1e6F > p.progress_timeout_s) {
    best_distance_at_ = now();
    start_recovery(RecoveryKind::no_progress, "no progress along the path");
    return;
  }
  const detail::Command limited = control_->limit(wanted, state_, now(), d);
  const Motion m = monitored(limited.v_mps, limited.w_radps);
  command(m.v_mps, m.w_radps);
}

NavState NavigatorImpl::step() {
  if (is_terminal(report_.state) || report_.state == NavState::idle) return report_.state;
  const hal::BaseStatus s = robot_.poll(state_, kPollWait);
  if (s != hal::BaseStatus::ok) {
    const double silent = std::chrono::duration<double>(Clock::now() - last_ok_poll_).count();
    if (silent > static_cast<double>(setup_.profile.link_fault_timeout_s) || s == hal::BaseStatus::not_connected)
      finish(NavState::fault, std::string("robot link: ") + hal::to_string(s));
    return report_.state;
  }
  last_ok_poll_ = Clock::now();
  const auto t0 = Clock::now();
  const core::Pose2 previous = pose_;
  if (first_stamp_ < 0) odometry_origin_ = state_.odometry;  // the robot stands at `start` now
  pose_ = core::compose(setup_.start, relative_to(odometry_origin_, state_.odometry));
  if (first_stamp_ < 0) {
    first_stamp_ = state_.stamp_us;
    best_distance_at_ = state_.stamp_us;
  } else {
    report_.path_length_m += static_cast<double>((pose_.position - previous.position).norm());
  }
  last_stamp_ = state_.stamp_us;
  report_.time_s = static_cast<double>(last_stamp_ - first_stamp_) / 1e6;
  report_.trajectory.push_back(pose_.position);
  ++report_.cycles;
  path_index_ = nearest_path_index();
  sense();
  if (ending_ != NavState::idle) {
    const bool still = std::fabs(state_.left_wheel_mps) < 0.005F && std::fabs(state_.right_wheel_mps) < 0.005F;
    if (still || now() - ending_since_ > 3 * hal::kMicrosPerSecond) {
      report_.state = ending_;
      trace("%s %s", to_string(ending_), report_.reason.c_str());
    } else {
      (void)robot_.stop();
    }
  } else if (report_.time_s > static_cast<double>(setup_.profile.max_time_s)) {
    finish(NavState::fault, "time-out: no arrival within " + std::to_string(setup_.profile.max_time_s) + " s");
  } else {
    if (report_.state == NavState::follow && now() - last_plan_us_ > static_cast<hal::Micros>(setup_.profile.replan_period_s * 1e6F))
      plan(true);
    if (report_.state == NavState::plan || report_.state == NavState::replan) plan(false);
    if (report_.state == NavState::recover) recover();
    else if (report_.state == NavState::follow) follow();
  }
  report_.cycle_us.push_back(micros_since(t0));
  return report_.state;
}

Navigator::Navigator(hal::RobotBase& robot) : impl_(std::make_unique<NavigatorImpl>(robot)) {}
Navigator::~Navigator() = default;
std::string Navigator::start(const NavigatorSetup& setup) { return impl_->start(setup); }
NavState Navigator::step() { return impl_->step(); }
NavState Navigator::run() {
  while (!is_terminal(step())) {
  }
  return impl_->report_.state;
}
NavState Navigator::state() const noexcept { return impl_->report_.state; }
const NavReport& Navigator::report() const noexcept { return impl_->report_; }
const core::OccupancyGridBase& Navigator::occupancy() const noexcept { return impl_->maps_->occupancy; }
core::GridView Navigator::costmap() const noexcept { return impl_->maps_->costmap.view(); }
core::Pose2 Navigator::pose() const noexcept { return impl_->pose_; }

}  // namespace fastnav::nav
