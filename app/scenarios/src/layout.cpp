#include "layout.hpp"

namespace fastnav::scenarios::detail {

std::unique_ptr<KnownMap> draw_known(const Layout& layout, const core::GridFrame& frame) {
  std::unique_ptr<KnownMap> known = closed_room(layout.width_m, layout.height_m, frame);
  for (const Box& b : layout.walls) paint(*known, frame, b, core::cost::lethal);
  for (const Box& b : layout.openings) paint(*known, frame, b, core::cost::free_space);
  return known;
}

Truth truth_of(const KnownMap& known, const std::vector<Box>& boxes, const core::GridFrame& frame) {
  auto truth = std::make_unique<MapGrid>(known);
  for (const Box& b : boxes) paint(*truth, frame, b, core::cost::lethal);
  return Truth{std::move(truth), frame};
}

Scenario assemble(Layout layout, TruthPlanner& planner, const core::RobotBody& body) {
  Scenario s;
  s.frame = frame_10cm();
  s.name = std::move(layout.name);
  s.known = draw_known(layout, s.frame);
  s.world = truth_of(*s.known, layout.unknown, s.frame).grid;
  s.start = layout.start;
  s.goal = layout.goal;
  s.unknown_obstacles = std::move(layout.unknown);
  const TruthPath truth = planner.plan(s.world->view(), s.frame, s.start.position, s.goal, body.radius_m);
  s.goal_reachable_in_truth = truth.reachable;
  s.truth_path_length_m = truth.length_m;
  return s;
}

}  // namespace fastnav::scenarios::detail
