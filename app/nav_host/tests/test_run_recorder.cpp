// The recorder builds the long report from the controller's calls: one trajectory point and
// one compute time a cycle, one time and expansion count a plan, a copy of each adopted path.
#include <catch2/catch.hpp>

#include <array>
#include <string>
#include <vector>

#include "fastnav/nav_host/run_recorder.hpp"

using namespace fastnav;

TEST_CASE("recorder: cycles, plans and adopted paths, and a trace line for each event that has one") {
  std::vector<std::string> lines;
  nav_host::RunRecorder recorder([&](const std::string& line) { lines.push_back(line); });
  nav::NavCycle c;
  c.pose.position = {1.0F, 2.0F};
  c.compute_us = 150;
  recorder.on_cycle(c);
  nav::NavEvent plan;
  plan.kind = nav::NavEventKind::plan;
  plan.count = 77;
  plan.compute_us = 90;
  recorder.on_event(plan);
  const std::array<core::Vec2, 2> path{core::Vec2{1.0F, 2.0F}, core::Vec2{3.0F, 2.0F}};
  nav::NavEvent adopted;
  adopted.kind = nav::NavEventKind::path_adopted;
  adopted.path = path;
  recorder.on_event(adopted);
  c.pose.position = {1.1F, 2.0F};
  c.compute_us = 40;
  recorder.on_cycle(c);
  const nav_host::RunRecord& r = recorder.record();
  REQUIRE(r.trajectory.size() == 2);
  CHECK(r.trajectory[1].x() == Approx(1.1F));
  CHECK(r.cycle_us == std::vector<double>{150.0, 40.0});
  CHECK(r.replan_us == std::vector<double>{90.0});
  CHECK(r.replan_expansions == std::vector<std::uint32_t>{77});
  REQUIRE(r.paths.size() == 1);
  CHECK(r.paths[0].size() == 2);
  CHECK(r.paths[0][1].x() == Approx(3.0F));
  REQUIRE(lines.size() == 1);  // the plan; an adopted path has no line
  CHECK(lines[0].find("plan from (0,0)") != std::string::npos);
}
