// The controller's values as sentences: the reasons and trace lines that logs, JSON, tests and
// the README read, word for word.
#include <catch2/catch.hpp>

#include "fastnav/core/grid.hpp"
#include "fastnav/nav_host/texts.hpp"

namespace {

using namespace fastnav;

nav::NavEvent at(nav::NavEventKind kind) {
  nav::NavEvent e;
  e.kind = kind;
  e.time_s = 12.3;
  e.position = {1.5F, 3.25F};
  return e;
}

}  // namespace

TEST_CASE("texts: every end reason reads as its sentence") {
  nav::EndReason r;
  CHECK(nav_host::describe(r).empty());
  r.cause = nav::EndCause::no_path;
  r.plan = core::PlanStatus::goal_blocked;
  r.count = 3;
  CHECK(nav_host::describe(r) ==
        "no path to the goal in the sensed map (goal_blocked) after clearing, re-sensing and 3 closer looks where only "
        "sensed obstacles block the way");
  r = nav::EndReason{};
  r.cause = nav::EndCause::boxed_in;
  r.count = 6;
  r.last_recovery = nav::RecoveryKind::contact;
  CHECK(nav_host::describe(r) == "boxed in: 6 recoveries without progress (last: stalled against an obstacle)");
  r = nav::EndReason{};
  r.cause = nav::EndCause::planner_failed;
  r.plan = core::PlanStatus::open_list_full;
  CHECK(nav_host::describe(r) == std::string("planner: ") + core::to_string(core::PlanStatus::open_list_full));
  r = nav::EndReason{};
  r.cause = nav::EndCause::link_lost;
  r.link = hal::BaseStatus::link_fault;
  CHECK(nav_host::describe(r) == std::string("robot link: ") + hal::to_string(hal::BaseStatus::link_fault));
  r = nav::EndReason{};
  r.cause = nav::EndCause::timed_out;
  r.limit_s = 600.0F;
  CHECK(nav_host::describe(r) == "time-out: no arrival within 600.000000 s");
}

TEST_CASE("texts: a refused set-up names what is wrong") {
  nav::NavigatorSetup setup;
  CHECK(nav_host::describe(nav::StartError::none, setup, 1024).empty());
  CHECK(nav_host::describe(nav::StartError::no_map, setup, 1024) == "no map given");
  const core::GridView big{nullptr, 2000, 30};
  setup.known_map = &big;
  CHECK(nav_host::describe(nav::StartError::map_too_large, setup, 1024) ==
        "map of 2000 x 30 cells is over the controller's 1024 x 1024");
  CHECK(nav_host::describe(nav::StartError::goal_outside, setup, 1024).find("goal") != std::string::npos);
  CHECK(nav_host::describe(nav::StartError::start_outside, setup, 1024).find("start") != std::string::npos);
}

TEST_CASE("texts: trace lines carry the time and place, then the event") {
  nav::NavEvent plan = at(nav::NavEventKind::plan);
  plan.periodic = true;
  plan.cell = {15, 32};
  plan.plan = core::PlanStatus::found;
  plan.cost_units = 2463;  // 2.5 cells of 985 units
  plan.count = 420;
  CHECK(nav_host::trace_line(plan) == "t=  12.30 ( 1.50,  3.25) plan (periodic) from (15,32): found, cost 2.5 cells, 420 expansions");
  nav::NavEvent rec = at(nav::NavEventKind::recovery);
  rec.recovery = nav::RecoveryKind::no_progress;
  rec.count = 2;
  CHECK(nav_host::trace_line(rec) == "t=  12.30 ( 1.50,  3.25) recover: no progress along the path (2 since progress)");
  nav::NavEvent backup = at(nav::NavEventKind::backup);
  backup.distance_m = 0.3F;
  CHECK(nav_host::trace_line(backup) == "t=  12.30 ( 1.50,  3.25) recover: back up 0.30 m over covered ground");
  nav::NavEvent end = at(nav::NavEventKind::end);
  end.state = nav::NavState::arrived;
  CHECK(nav_host::trace_line(end) == "t=  12.30 ( 1.50,  3.25) arrived ");
  CHECK(nav_host::trace_line(at(nav::NavEventKind::path_adopted)).empty());
}
