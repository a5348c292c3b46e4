// The hand-made small scenarios: the paper's room and the occupancy evaluation's two-room office.
#include <algorithm>

#include "layout.hpp"

namespace fastnav::scenarios {

Scenario paper_room(int obstacles, const core::RobotBody& body) {
  detail::Layout l;
  const int n = std::clamp(obstacles, 0, 2);
  l.name = "paper-room";
  l.width_m = 6.0F;
  l.height_m = 8.0F;
  const Box o1{2.2F, 3.0F, 2.8F, 3.6F}, o2{3.3F, 4.6F, 3.9F, 5.2F};
  if (n >= 1) l.unknown.push_back(o1);
  if (n >= 2) l.unknown.push_back(o2);
  l.start = core::Pose2{core::Vec2{1.0F, 1.0F}, core::deg_to_rad(90.0F)};
  l.goal = core::Vec2{5.0F, 7.0F};
  TruthPlanner planner;
  return detail::assemble(std::move(l), planner, body);
}

Scenario two_room_office(const core::RobotBody& body) {
  detail::Layout l;
  l.name = "two-room-office";
  l.width_m = 16.0F;
  l.height_m = 10.0F;
  // One wall at x = 8 m, open at y 3.5-4.7 m and 5.3-6.5 m.
  l.walls = {{7.9F, 0.0F, 8.1F, 3.5F}, {7.9F, 4.7F, 8.1F, 5.3F}, {7.9F, 6.5F, 8.1F, 10.0F}};
  l.unknown = {{3.0F, 2.0F, 3.6F, 2.6F}, {4.5F, 6.8F, 5.1F, 7.4F}, {11.0F, 2.5F, 11.8F, 3.1F}, {12.0F, 6.5F, 12.6F, 7.3F}};
  l.start = core::Pose2{core::Vec2{1.2F, 1.2F}, 0.0F};
  l.goal = core::Vec2{14.5F, 8.8F};
  TruthPlanner planner;
  return detail::assemble(std::move(l), planner, body);
}

}  // namespace fastnav::scenarios
