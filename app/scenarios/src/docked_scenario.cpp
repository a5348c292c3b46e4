// Docked scenarios: where robots start. The rooms and offices of random_scenario, but the
// robot stands 0.05-0.30 m from a wall and faces it: in the open, in a pocket of known walls
// open behind it (a dock), in a pocket whose sides the map lacks, or with an unknown box beside
// it. The goal and the boxes are drawn as in random_scenario (generator.hpp).
#include <algorithm>
#include <cmath>

#include "generator.hpp"

namespace fastnav::scenarios {

namespace {

constexpr int kStartAttempts = 400;
constexpr float kStartMarginM = 0.02F;  // the start disc keeps this from everything

enum class Kind : std::uint8_t { wall, known_pocket, unknown_pocket, box_beside };

/// A wall the robot faces: the outward normal of the region's side (from the robot to the
/// wall) and the coordinate of the wall's face.
struct Side {
  core::Vec2 normal;
  float face_m;
};

Side side_of(const detail::Region& r, std::int32_t which) {
  const float c = detail::kCellM;
  switch (which) {
    case 0: return {{-1.0F, 0.0F}, c * static_cast<float>(r.x0)};
    case 1: return {{1.0F, 0.0F}, c * static_cast<float>(r.x1)};
    case 2: return {{0.0F, -1.0F}, c * static_cast<float>(r.y0)};
    default: return {{0.0F, 1.0F}, c * static_cast<float>(r.y1)};
  }
}

/// The box [a, b] spanned by two corners in any order.
Box spanned(const core::Vec2& a, const core::Vec2& b) {
  return {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
}

/// Whether the wall is solid (lethal in `known`) for `half_length_m` either side of `at` on
/// the face, one cell beyond it: a doorway there would not be a wall to face.
bool solid_wall(const KnownMap& known, const core::Vec2& at, const core::Vec2& normal, float half_length_m) {
  const core::Vec2 along{-normal.y(), normal.x()};
  const core::GridFrame f = detail::frame_10cm();
  for (float s = -half_length_m; s <= half_length_m + 1e-4F; s += 0.5F * detail::kCellM) {
    const core::Vec2 p = at + s * along + 0.5F * detail::kCellM * normal;
    if (known.view().at(f.cell_of(p)) != core::cost::lethal) return false;
  }
  return true;
}

}  // namespace

Scenario docked_scenario(std::uint64_t seed, const core::RobotBody& body) {
  detail::Draw d{core::Random(seed ^ 0x646F636B6564ULL)};  // a stream apart from random_scenario's
  const bool walled_off = seed % 5 == 0;
  detail::Plan p = seed % 2 == 1 ? detail::room_plan(d, walled_off) : detail::office_plan(d, walled_off);
  detail::Layout& l = p.layout;
  l.name = "docked";
  const core::GridFrame frame = detail::frame_10cm();
  const auto kind = static_cast<Kind>((seed / 2) % 4);

  // The start: a solid stretch of one of the start region's walls, the robot facing it.
  const std::unique_ptr<KnownMap> plain = detail::draw_known(l, frame);
  const detail::Region& r = p.start_region;
  const float radius = body.radius_m;
  std::vector<Box> start_walls, start_boxes;  // known pocket sides; the truth's own
  bool placed = false;
  for (int attempt = 0; attempt < kStartAttempts && !placed; ++attempt) {
    const Side side = side_of(r, d.between(0, 3));
    const core::Vec2 along{-side.normal.y(), side.normal.x()};
    const bool along_x = side.normal.y() != 0.0F;
    const std::int32_t lo = along_x ? r.x0 : r.y0, hi = along_x ? r.x1 : r.y1;
    if (hi - lo < 14) continue;
    const float s = detail::kCellM * static_cast<float>(d.between(lo + 7, hi - 7)) + 0.05F;
    const float gap = 0.01F * static_cast<float>(d.between(5, 30));
    const core::Vec2 face = along_x ? core::Vec2{s, side.face_m} : core::Vec2{side.face_m, s};
    // Solid well beyond the pocket, so a dock never narrows a doorway.
    if (!solid_wall(*plain, face, side.normal, 1.4F)) continue;
    const core::Vec2 centre = face - (radius + gap) * side.normal;
    // Facing the wall, give or take a few degrees, as a robot parks.
    const float heading = std::atan2(side.normal.y(), side.normal.x()) +
                          core::deg_to_rad(static_cast<float>(d.between(-5, 5)));
    start_walls.clear();
    start_boxes.clear();
    if (kind == Kind::known_pocket || kind == Kind::unknown_pocket) {
      // Two sides from the wall to 0.6-1.0 m out, 0.10-0.25 m either side of the robot.
      const float depth = 0.01F * static_cast<float>(d.between(60, 100));
      const float side_gap = 0.01F * static_cast<float>(d.between(10, 25));
      for (const float sign : {-1.0F, 1.0F}) {
        const core::Vec2 inner = face + sign * (radius + side_gap) * along;
        const Box wall = spanned(inner, inner - depth * side.normal + sign * detail::kCellM * along);
        (kind == Kind::known_pocket ? start_walls : start_boxes).push_back(wall);
      }
    } else if (kind == Kind::box_beside) {
      // A box the map lacks, 0.05-0.15 m beside the robot's disc, against the wall.
      const float sign = d.one_in(2) ? 1.0F : -1.0F;
      const float lateral = radius + 0.01F * static_cast<float>(d.between(5, 15));
      const float size = 0.01F * static_cast<float>(d.between(30, 50));
      const core::Vec2 corner = face + sign * lateral * along;
      start_boxes.push_back(spanned(corner, corner - size * side.normal + sign * size * along));
    }
    detail::Layout trial = l;
    for (const Box& w : start_walls) trial.walls.push_back(w);
    const std::unique_ptr<KnownMap> known = detail::draw_known(trial, frame);
    const detail::Truth truth = detail::truth_of(*known, start_boxes, frame);
    if (!truth.disc_free(centre, radius + kStartMarginM)) continue;
    l = trial;
    l.unknown = start_boxes;
    l.start = core::Pose2{centre, core::wrap_angle(heading)};
    placed = true;
  }
  if (!placed) l.start = core::Pose2{frame.center_of({(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2}), 0.0F};

  const std::unique_ptr<KnownMap> known = detail::draw_known(l, frame);
  if (p.walled_off) l.unknown.push_back(p.closing);
  detail::Truth truth = detail::truth_of(*known, l.unknown, frame);
  l.goal = detail::draw_point(d, truth, p.goal_region, &l.start.position);
  TruthPlanner planner;
  detail::add_boxes(d, p, truth, planner, known->width(), known->height(), body, radius + 0.5F);
  return detail::assemble(std::move(l), planner, body);
}

}  // namespace fastnav::scenarios
