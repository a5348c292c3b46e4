#include "fastnav/navigator/navigator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "backup_room.hpp"
#include "closer_look.hpp"
#include "collision_monitor.hpp"
#include "control.hpp"
#include "cycle.hpp"
#include "escape.hpp"
#include "fastnav/core/cost.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "progress.hpp"
#include "recovery.hpp"
#include "route.hpp"
#include "sensed_map.hpp"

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

constexpr hal::Micros kPollWait = 250 * hal::kMicrosPerMilli;  // 2.5 SIP periods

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

}  // namespace

using detail::RecoveryKind;

/// The state machine over the parts: the sensed map (sensed_map.hpp), the route
/// (route.hpp), the follower and limiters (control.hpp), the collision monitor, the recovery
/// and its backup room, progress, and the closer look. It decides; they do.
class NavigatorImpl {
 public:
  explicit NavigatorImpl(hal::RobotBase& robot) : robot_(robot) {}

  std::string start(const NavigatorSetup& setup);
  NavState step();

  hal::RobotBase& robot_;
  detail::SensedMap sensed_;
  detail::Route route_;
  NavigatorSetup setup_{};
  core::RobotDescription robot_model_{};  ///< the robot's body, ring and limits, from the base
  std::unique_ptr<detail::Control> control_;
  NavReport report_{};
  core::CellXY goal_cell_{};
  core::Pose2 pose_{};
  hal::RobotState state_{};
  hal::Micros first_stamp_ = -1, last_stamp_ = -1, last_plan_us_ = 0;
  core::Pose2 odometry_origin_{};  ///< the odometry when the run started (a robot's counters need not be 0)
  Clock::time_point last_ok_poll_{};
  detail::Progress progress_;
  detail::Recovery recovery_;
  bool no_path_recovered_ = false;
  detail::CloserLook closer_look_;
  NavState ending_ = NavState::idle;    ///< a terminal state waiting for the robot to stop
  hal::Micros ending_since_ = 0;

 private:
  detail::Cycle cycle() const {
    return detail::Cycle{setup_.profile, robot_model_, setup_.frame, *setup_.known_map, sensed_.costmap(),
                         pose_, state_, report_.path_length_m, report_.trajectory};
  }
  void sense();
  void plan(bool periodic);
  void follow();
  void start_recovery(RecoveryKind kind, const char* why);
  bool look_closer(core::CellXY start);
  void recover();
  void finish(NavState s, std::string reason);
  core::CostmapParams costmap_params() const { return setup_.profile.costmap_for(robot_model_.body.radius_m); }
  float distance_to_goal() const { return (setup_.goal - pose_.position).norm(); }
  hal::Micros now() const { return state_.stamp_us; }
  void command(float v, float w) { (void)robot_.set_velocity(v, w); }
  void command(const detail::Motion& m) { command(m.v_mps, m.w_radps); }
  void trace(const char* format, ...) __attribute__((format(printf, 2, 3)));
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
  if (map.width > kMaxMapSide || map.height > kMaxMapSide)
    return "map of " + std::to_string(map.width) + " x " + std::to_string(map.height) + " cells is over the controller's " +
           std::to_string(kMaxMapSide) + " x " + std::to_string(kMaxMapSide);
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
  if (!sensed_.reset(map, setup.frame, costmap_params(), setup_.profile))
    return "the costmap cannot take this map and profile (an inflation radius below the inscribed one?)";
  route_.reset(setup_.profile.incremental_planner, setup_.frame);
  control_ = std::make_unique<detail::Control>(setup_.profile, robot_model_);
  report_ = NavReport{};
  report_.profile_clamped = clamped;
  for (std::uint8_t i = 0; i < clamped.count && setup_.trace; ++i) trace("profile clamped: %s", to_string(clamped.items[i]).c_str());
  report_.state = NavState::plan;
  first_stamp_ = last_stamp_ = -1;
  progress_.start(0);
  no_path_recovered_ = false;
  closer_look_.reset();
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

void NavigatorImpl::sense() {
  const core::CellSpan costs = sensed_.sense(pose_, state_, robot_model_);
  if (costs.size > 0 && (report_.state == NavState::follow) &&
      (route_.blocked(sensed_.costmap()) || route_.touched_by(costs, setup_.profile.corridor_m)))
    report_.state = NavState::replan;
}

void NavigatorImpl::plan(bool periodic) {
  core::CellXY start = setup_.frame.cell_of(pose_.position);
  const core::GridView view = sensed_.costmap();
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
  const detail::Route::Outcome out = route_.plan(view, start, goal_cell_, sensed_.pending(), escape, pose_.position,
                                                 setup_.goal, periodic, setup_.profile.replan_keep_fraction);
  const core::PlanResult& r = out.result;
  report_.replan_us.push_back(out.micros);
  report_.replan_expansions.push_back(r.expansions);
  trace("plan%s from (%d,%d): %s, cost %.1f cells, %u expansions", periodic ? " (periodic)" : "", start.x, start.y,
        core::to_string(r.status), r.cost(), r.expansions);
  sensed_.plan_taken();
  last_plan_us_ = now();
  if (r.status != core::PlanStatus::found) {
    if (r.status == core::PlanStatus::no_path || r.status == core::PlanStatus::start_blocked ||
        r.status == core::PlanStatus::goal_blocked) {
      if (!no_path_recovered_) {
        start_recovery(RecoveryKind::no_path, "no path");
        return;
      }
      if (look_closer(start)) return;
      finish(NavState::unreachable, std::string("no path to the goal in the sensed map (") + core::to_string(r.status) +
                                        ") after clearing, re-sensing and " + std::to_string(closer_look_.count()) +
                                        " closer looks where only sensed obstacles block the way");
      return;
    }
    finish(NavState::fault, std::string("planner: ") + core::to_string(r.status));
    return;
  }
  if (!out.adopted) {  // a periodic plan no better than the route we are on
    report_.state = NavState::follow;
    return;
  }
  const std::span<const core::Vec2> path = route_.metres();
  if (!report_.paths.empty()) ++report_.replans;
  report_.paths.emplace_back(path.begin(), path.end());
  control_->reset_path();
  progress_.new_path(route_.length_m());
  no_path_recovered_ = false;
  report_.state = NavState::follow;
}

bool NavigatorImpl::look_closer(core::CellXY start) {
  const Profile& p = setup_.profile;
  if (!closer_look_.look(route_, sensed_, *setup_.known_map, setup_.frame, costmap_params(), start, goal_cell_, setup_.goal,
                         p.clear_radius_m, p.max_closer_looks))
    return false;
  ++report_.recoveries;
  trace("look closer (%d): only sensed obstacles block the known map's way", closer_look_.count());
  no_path_recovered_ = false;  // the next no-path starts with a fresh look round
  report_.state = NavState::replan;
  return true;
}

void NavigatorImpl::start_recovery(RecoveryKind kind, const char* why) {
  ++report_.recoveries;
  const int since_progress = progress_.recovered();
  if (since_progress > setup_.profile.max_recoveries) {
    finish(NavState::unreachable, std::string("boxed in: ") + std::to_string(setup_.profile.max_recoveries) +
                                      " recoveries without progress (last: " + why + ")");
    return;
  }
  trace("recover: %s (%d since progress)", why, since_progress);
  const detail::Cycle c = cycle();
  // Without rear sonars the robot backs up only over ground it has just covered.
  recovery_.begin(kind, c, kind == RecoveryKind::no_path ? 0.0F : detail::safe_backup_m(c));
  if (recovery_.backing_up())
    trace("recover: back up %.2f m over %s", static_cast<double>(recovery_.backup_m()),
          robot_model_.sonars.has_rear() ? "ground the rear sonars see free" : "covered ground");
  if (kind == RecoveryKind::contact) sensed_.mark_contact(pose_, state_, robot_model_.body.radius_m);
  // Otherwise forget what was sensed nearby, then look again: a false echo must not wall us in.
  else sensed_.forget_around(pose_.position, setup_.profile.clear_radius_m);
  if (kind == RecoveryKind::no_path) no_path_recovered_ = true;
  report_.state = NavState::recover;
}

void NavigatorImpl::recover() {
  if (!recovery_.done()) command(recovery_.step(cycle()));
  if (recovery_.done()) {
    route_.clear();
    report_.state = NavState::replan;
  }
}

void NavigatorImpl::follow() {
  const Profile& p = setup_.profile;
  if (state_.left_stall || state_.right_stall || state_.front_bumpers != 0) {
    start_recovery(RecoveryKind::contact, "stalled against an obstacle");
    return;
  }
  const bool starting = report_.path_length_m < static_cast<double>(detail::kStartMoveM);
  const detail::Command wanted = control_->follow(pose_, route_.metres(), state_, 0.1F, starting);
  if (wanted.arrived) {
    finish(NavState::arrived, {});
    return;
  }
  if (!progress_.update(wanted.path_distance_m, now(), p.progress_m, p.progress_timeout_s)) {
    start_recovery(RecoveryKind::no_progress, "no progress along the path");
    return;
  }
  const detail::Command limited = control_->limit(wanted, state_, now(), distance_to_goal());
  command(detail::monitored(cycle(), limited.v_mps, limited.w_radps));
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
    progress_.start(state_.stamp_us);
  } else {
    report_.path_length_m += static_cast<double>((pose_.position - previous.position).norm());
  }
  last_stamp_ = state_.stamp_us;
  report_.time_s = static_cast<double>(last_stamp_ - first_stamp_) / 1e6;
  report_.trajectory.push_back(pose_.position);
  ++report_.cycles;
  route_.locate(pose_.position);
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
const core::OccupancyGridBase& Navigator::occupancy() const noexcept { return impl_->sensed_.occupancy(); }
core::GridView Navigator::costmap() const noexcept { return impl_->sensed_.costmap(); }
core::Pose2 Navigator::pose() const noexcept { return impl_->pose_; }

}  // namespace fastnav::nav
