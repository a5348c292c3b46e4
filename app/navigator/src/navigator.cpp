#include "fastnav/navigator/navigator.hpp"

#include <algorithm>
#include <cmath>

#include "backup_room.hpp"
#include "collision_monitor.hpp"
#include "fastnav/core/cost.hpp"
#include "fastnav/navigator/detail/escape.hpp"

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

const char* to_string(RecoveryKind k) noexcept {
  switch (k) {
    case RecoveryKind::contact: return "stalled against an obstacle";
    case RecoveryKind::no_progress: return "no progress along the path";
    case RecoveryKind::no_path: return "no path";
  }
  return "?";
}

const char* to_string(EndCause c) noexcept {
  switch (c) {
    case EndCause::none: return "none";
    case EndCause::no_path: return "no path";
    case EndCause::boxed_in: return "boxed in";
    case EndCause::planner_failed: return "planner failed";
    case EndCause::link_lost: return "link lost";
    case EndCause::timed_out: return "timed out";
  }
  return "?";
}

namespace {

constexpr hal::Micros kPollWait = 250 * hal::kMicrosPerMilli;  // 2.5 SIP periods

}  // namespace

Navigator::Navigator(hal::RobotBase& robot, NavigatorStorageBase& storage, const hal::Clock& clock) noexcept
    : robot_(robot), storage_(storage), clock_(clock), sensed_(storage), route_(storage, clock), belief_(storage) {}

NavEvent Navigator::event(NavEventKind kind) const {
  NavEvent e;
  e.kind = kind;
  e.time_s = report_.time_s;
  e.position = pose_.position;
  return e;
}

StartError Navigator::start(const NavigatorSetup& setup) {
  if (setup.known_map == nullptr) return StartError::no_map;
  const core::GridView& map = *setup.known_map;
  if (map.width > storage_.max_side || map.height > storage_.max_side) return StartError::map_too_large;
  setup_ = setup;
  robot_model_ = robot_.description();
  if (!(robot_model_.body.radius_m > 0.0F) || !(robot_model_.body.wheel_track_m > 0.0F)) return StartError::no_body;
  const ProfileClamps clamped = clamp_to_robot(setup_.profile, robot_model_.limits);
  const core::CellXY s = setup.frame.cell_of(setup.start.position);
  goal_cell_ = setup.frame.cell_of(setup.goal);
  auto inside = [&](core::CellXY c) { return c.x >= 0 && c.y >= 0 && c.x < map.width && c.y < map.height; };
  if (!inside(s)) return StartError::start_outside;
  if (!inside(goal_cell_)) return StartError::goal_outside;
  if (setup_.profile.incremental_planner && storage_.dstar == nullptr) return StartError::no_incremental_planner;
  if (setup_.profile.planner == SearchPlanner::jps && storage_.jump_point == nullptr)
    return StartError::no_jump_point_planner;
  if (!sensed_.reset(map, setup.frame, costmap_params(), setup_.profile)) return StartError::costmap_refused;
  switch (belief_.reset(map, setup.frame, setup.start, setup_.profile, robot_model_)) {
    case detail::BeliefStart::ok: break;
    case detail::BeliefStart::no_localizer: return StartError::no_localizer;
    case detail::BeliefStart::field_refused: return StartError::field_refused;
  }
  pose_ = setup.start;
  route_.reset(setup_.profile.incremental_planner, setup_.profile.planner == SearchPlanner::jps, setup_.frame);
  control_.emplace(setup_.profile, robot_model_);
  report_ = NavReport{};
  report_.profile_clamped = clamped;
  for (std::uint8_t i = 0; i < clamped.count; ++i) {
    NavEvent e = event(NavEventKind::profile_clamped);
    e.clamp = clamped.items[i];
    emit(e);
  }
  report_.state = NavState::plan;
  first_stamp_ = last_stamp_ = -1;
  trail_.reset(storage_.trail);
  progress_.start(0);
  monitor_held_since_ = -1;
  no_path_recovered_ = false;
  closer_look_.reset();
  recovery_.reset();
  ending_ = NavState::idle;
  ending_reason_ = EndReason{};
  last_ok_poll_ = clock_.now_us();
  (void)robot_.enable_motors(true);
  return StartError::none;
}

void Navigator::finish(NavState s, const EndReason& reason) {
  (void)robot_.stop();
  report_.end = reason;
  if (s == NavState::fault) {
    NavEvent e = event(NavEventKind::end);
    e.state = s;
    e.end = reason;
    emit(e);
    report_.state = s;
    return;
  }
  // Arrived or unreachable: the run ends once the robot stands still.
  ending_ = s;
  ending_reason_ = reason;
  ending_since_ = now();
}

void Navigator::relocalized() {
  // What the sonars marked near the robot was placed from the pose before the jump: forget it
  // (it is sensed again within a few cycles) and plan from the new pose.
  sensed_.forget_around(pose_.position, setup_.profile.clear_radius_m);
  NavEvent e = event(NavEventKind::relocalized);
  e.distance_m = belief_.jump_m();
  emit(e);
  if (report_.state == NavState::follow) report_.state = NavState::replan;
}

void Navigator::sense() {
  const core::CellSpan costs = sensed_.sense(pose_, state_, robot_model_);
  if (costs.size > 0 && (report_.state == NavState::follow) &&
      (route_.blocked(sensed_.costmap()) || route_.touched_by(costs, setup_.profile.corridor_m)))
    report_.state = NavState::replan;
}

void Navigator::plan(bool periodic) {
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
      NavEvent e = event(NavEventKind::escape);
      e.cell = escape.exit;
      e.count = escape.size;
      emit(e);
      start = escape.exit;
    }
  }
  const detail::Route::Outcome out = route_.plan(view, start, goal_cell_, sensed_.pending(), escape, pose_.position,
                                                 setup_.goal, periodic, setup_.profile.replan_keep_fraction);
  const core::PlanResult& r = out.result;
  ++report_.plans;
  report_.max_plan_us = std::max(report_.max_plan_us, out.micros);
  {
    NavEvent e = event(NavEventKind::plan);
    e.periodic = periodic;
    e.cell = start;
    e.plan = r.status;
    e.cost_units = r.cost_units;
    e.count = r.expansions;
    e.compute_us = out.micros;
    emit(e);
  }
  sensed_.plan_taken();
  last_plan_us_ = now();
  if (r.status != core::PlanStatus::found) {
    if (r.status == core::PlanStatus::no_path || r.status == core::PlanStatus::start_blocked ||
        r.status == core::PlanStatus::goal_blocked) {
      if (!no_path_recovered_) {
        start_recovery(RecoveryKind::no_path);
        return;
      }
      if (look_closer(start)) return;
      EndReason why;
      why.cause = EndCause::no_path;
      why.plan = r.status;
      why.count = closer_look_.count();
      finish(NavState::unreachable, why);
      return;
    }
    EndReason why;
    why.cause = EndCause::planner_failed;
    why.plan = r.status;
    finish(NavState::fault, why);
    return;
  }
  if (!out.adopted) {  // a periodic plan no better than the route we are on
    report_.state = NavState::follow;
    return;
  }
  if (report_.paths > 0) ++report_.replans;
  ++report_.paths;
  {
    NavEvent e = event(NavEventKind::path_adopted);
    e.path = route_.metres();
    emit(e);
  }
  control_->reset_path();
  progress_.new_path(route_.length_m());
  no_path_recovered_ = false;
  report_.state = NavState::follow;
}

bool Navigator::look_closer(core::CellXY start) {
  const Profile& p = setup_.profile;
  if (!closer_look_.look(route_, sensed_, storage_.known_costmap, *setup_.known_map, setup_.frame, costmap_params(),
                         start, goal_cell_, setup_.goal, p.clear_radius_m, p.max_closer_looks))
    return false;
  ++report_.recoveries;
  NavEvent e = event(NavEventKind::closer_look);
  e.count = static_cast<std::uint32_t>(closer_look_.count());
  emit(e);
  no_path_recovered_ = false;  // the next no-path starts with a fresh look round
  progress_.restart_clock(now());
  report_.state = NavState::replan;
  return true;
}

void Navigator::start_recovery(RecoveryKind kind) {
  ++report_.recoveries;
  monitor_held_since_ = -1;
  const int since_progress = progress_.recovered();
  if (since_progress > setup_.profile.max_recoveries) {
    EndReason why;
    why.cause = EndCause::boxed_in;
    why.count = setup_.profile.max_recoveries;
    why.last_recovery = kind;
    finish(NavState::unreachable, why);
    return;
  }
  {
    NavEvent e = event(NavEventKind::recovery);
    e.recovery = kind;
    e.count = static_cast<std::uint32_t>(since_progress);
    emit(e);
  }
  const detail::Cycle c = cycle();
  // Without rear sonars the robot backs up only over ground it has just covered.
  recovery_.begin(kind, c, kind == RecoveryKind::no_path ? 0.0F : detail::safe_backup_m(c));
  if (recovery_.backing_up()) {
    NavEvent e = event(NavEventKind::backup);
    e.distance_m = recovery_.backup_m();
    e.rear_sonars = robot_model_.sonars.has_rear();
    emit(e);
  }
  if (kind == RecoveryKind::contact) sensed_.mark_contact(pose_, state_, robot_model_.body.radius_m);
  // Otherwise forget what was sensed nearby, then look again: a false echo must not wall us in.
  else sensed_.forget_around(pose_.position, setup_.profile.clear_radius_m);
  // No progress along the path: the way ahead did not let the robot through (a gap the
  // costmap left open, narrower than the body and the monitor's margin need). Mark it, so the
  // next plan goes another way first; a later look round or closer look forgets it again.
  if (kind == RecoveryKind::no_progress)
    sensed_.mark_stuck(pose_.position, route_.ahead_of(pose_.position, robot_model_.body.radius_m + 0.1F),
                       robot_model_.body.radius_m);
  if (kind == RecoveryKind::no_path) no_path_recovered_ = true;
  report_.state = NavState::recover;
}

void Navigator::recover() {
  // A bumper pressed while looking round (the robot still carrying its speed, or a turn in
  // place with unequal wheels shifting the body) is a contact: mark it and back away from it,
  // instead of turning on against it.
  if (!recovery_.done() && recovery_.kind() != RecoveryKind::contact && state_.front_bumpers != 0) {
    start_recovery(RecoveryKind::contact);
    return;
  }
  if (!recovery_.done()) command(recovery_.step(cycle()));
  if (recovery_.done()) {
    progress_.restart_clock(now());
    route_.clear();
    report_.state = NavState::replan;
  }
}

void Navigator::follow() {
  const Profile& p = setup_.profile;
  if (state_.left_stall || state_.right_stall || state_.front_bumpers != 0) {
    start_recovery(RecoveryKind::contact);
    return;
  }
  const bool starting = report_.path_length_m < static_cast<double>(detail::kStartMoveM);
  const detail::Command wanted = control_->follow(pose_, route_.metres(), state_, 0.1F, starting);
  if (wanted.arrived) {
    finish(NavState::arrived, EndReason{});
    return;
  }
  if (!progress_.update(wanted.path_distance_m, now(), p.progress_m, p.progress_timeout_s)) {
    start_recovery(RecoveryKind::no_progress);
    return;
  }
  const detail::Command limited = control_->limit(wanted, state_, now(), distance_to_goal());
  const bool wedged = monitor_held_since_ >= 0 &&
                      now() - monitor_held_since_ >= static_cast<hal::Micros>(p.monitor_creep_after_s * 1e6F);
  bool held = false;
  const detail::Motion out = detail::monitored(cycle(), limited.v_mps, limited.w_radps, wedged, &held);
  if (!held) monitor_held_since_ = -1;
  else if (monitor_held_since_ < 0) monitor_held_since_ = now();
  command(out);
}

NavState Navigator::step() {
  if (is_terminal(report_.state) || report_.state == NavState::idle) return report_.state;
  const hal::BaseStatus s = robot_.poll(state_, kPollWait);
  if (s != hal::BaseStatus::ok) {
    const hal::Micros silent_us = clock_.now_us() - last_ok_poll_;
    if (static_cast<double>(silent_us) / 1e6 > static_cast<double>(setup_.profile.link_fault_timeout_s) ||
        s == hal::BaseStatus::not_connected) {
      EndReason why;
      why.cause = EndCause::link_lost;
      why.link = s;
      finish(NavState::fault, why);
    }
    return report_.state;
  }
  const hal::Micros t0 = clock_.now_us();
  last_ok_poll_ = t0;
  const core::Pose2 previous = belief_.dead_reckoned();
  belief_.update(state_, robot_model_.sonars, sensed_);
  const hal::Micros localize_us = belief_.localizing() ? std::max<hal::Micros>(1, clock_.now_us() - t0) : 0;
  pose_ = belief_.pose();
  if (first_stamp_ < 0) {
    first_stamp_ = state_.stamp_us;
    progress_.start(state_.stamp_us);
  } else {
    report_.path_length_m += static_cast<double>((belief_.dead_reckoned().position - previous.position).norm());
  }
  if (belief_.jumped()) relocalized();
  last_stamp_ = state_.stamp_us;
  report_.time_s = static_cast<double>(last_stamp_ - first_stamp_) / 1e6;
  trail_.push(pose_.position);
  ++report_.cycles;
  route_.locate(pose_.position);
  sense();
  if (ending_ != NavState::idle) {
    const bool still = std::fabs(state_.left_wheel_mps) < 0.005F && std::fabs(state_.right_wheel_mps) < 0.005F;
    if (still || now() - ending_since_ > 3 * hal::kMicrosPerSecond) {
      report_.state = ending_;
      NavEvent e = event(NavEventKind::end);
      e.state = ending_;
      e.end = ending_reason_;
      emit(e);
    } else {
      (void)robot_.stop();
    }
  } else if (report_.time_s > static_cast<double>(setup_.profile.max_time_s)) {
    EndReason why;
    why.cause = EndCause::timed_out;
    why.limit_s = setup_.profile.max_time_s;
    finish(NavState::fault, why);
  } else {
    if (report_.state == NavState::follow && now() - last_plan_us_ > static_cast<hal::Micros>(setup_.profile.replan_period_s * 1e6F))
      plan(true);
    if (report_.state == NavState::plan || report_.state == NavState::replan) plan(false);
    if (report_.state == NavState::recover) recover();
    else if (report_.state == NavState::follow) follow();
  }
  const hal::Micros compute_us = clock_.now_us() - t0;
  report_.last_cycle_us = compute_us;
  report_.max_cycle_us = std::max(report_.max_cycle_us, compute_us);
  if (setup_.observer != nullptr) {
    NavCycle c;
    c.time_s = report_.time_s;
    c.pose = pose_;
    c.state = report_.state;
    c.compute_us = compute_us;
    c.localize_us = localize_us;
    c.pose_spread_m = belief_.estimate().spread_m;
    setup_.observer->on_cycle(c);
  }
  return report_.state;
}

NavState Navigator::run() {
  while (!is_terminal(step())) {
  }
  return report_.state;
}

}  // namespace fastnav::nav
