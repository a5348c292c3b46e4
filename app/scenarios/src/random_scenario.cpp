// Generated scenarios: a room or an office, start and goal, unknown boxes (generator.hpp).
#include "generator.hpp"

namespace fastnav::scenarios {

Scenario random_scenario(std::uint64_t seed, const core::RobotBody& body) {
  detail::Draw d{core::Random(seed)};
  const bool walled_off = seed % 5 == 0;
  detail::Plan p = seed % 2 == 1 ? detail::room_plan(d, walled_off) : detail::office_plan(d, walled_off);
  detail::Layout& l = p.layout;
  l.name = "random";
  const core::GridFrame frame = detail::frame_10cm();
  const std::unique_ptr<KnownMap> known = detail::draw_known(l, frame);
  if (p.walled_off) l.unknown.push_back(p.closing);
  detail::Truth truth = detail::truth_of(*known, l.unknown, frame);

  l.start.position = detail::draw_point(d, truth, p.start_region, nullptr);
  l.start.heading = core::wrap_angle(core::deg_to_rad(static_cast<float>(d.between(0, 359))));
  l.goal = detail::draw_point(d, truth, p.goal_region, &l.start.position);

  TruthPlanner planner;
  detail::add_boxes(d, p, truth, planner, known->width(), known->height(), body);
  return detail::assemble(std::move(l), planner, body);
}

}  // namespace fastnav::scenarios
