// The 100 m x 100 m office: a fixed layout of corridors and rooms, big enough to time the
// controller on a 1000 x 1000-cell map.
#include <array>

#include "layout.hpp"

namespace fastnav::scenarios {

namespace {
constexpr float kSide = 100.0F;
constexpr float kWall = 0.2F;
constexpr float kHalfCorridor = 1.0F;  // corridors are 2 m wide
constexpr float kRoomWidth = 5.0F;
constexpr std::array<float, 5> kEastWest{10.0F, 30.0F, 50.0F, 70.0F, 90.0F};  // corridor centre lines, y
constexpr std::array<float, 3> kNorthSouth{10.0F, 50.0F, 90.0F};              // corridor centre lines, x

bool in_north_south_corridor(float x) {
  for (float c : kNorthSouth)
    if (x > c - 2.0F && x < c + 2.0F) return true;
  return false;
}
}  // namespace

Scenario office_1000(const core::RobotBody& body) {
  detail::Layout l;
  l.name = "office-1000";
  l.width_m = kSide;
  l.height_m = kSide;
  const float h = kHalfCorridor;
  for (float y : kEastWest) {  // both walls of each east-west corridor
    l.walls.push_back({0.0F, y - h - kWall, kSide, y - h});
    l.walls.push_back({0.0F, y + h, kSide, y + h + kWall});
  }
  for (float x : kNorthSouth) {
    l.walls.push_back({x - h - kWall, 0.0F, x - h, kSide});
    l.walls.push_back({x + h, 0.0F, x + h + kWall, kSide});
  }
  // Back-to-back rooms between two corridors are split halfway.
  for (float y = 20.0F; y < kSide - 10.0F; y += 20.0F) l.walls.push_back({0.0F, y - 0.1F, kSide, y + 0.1F});
  for (float x = kRoomWidth; x < kSide; x += kRoomWidth)
    if (!in_north_south_corridor(x)) l.walls.push_back({x - 0.1F, 0.0F, x + 0.1F, kSide});
  // The corridors are carved through everything; then every room gets a 1.2 m door.
  for (float y : kEastWest) l.openings.push_back({0.0F, y - h, kSide, y + h});
  for (float x : kNorthSouth) l.openings.push_back({x - h, 0.0F, x + h, kSide});
  for (float y : kEastWest) {
    for (float x = 0.0F; x < kSide; x += kRoomWidth) {
      l.openings.push_back({x + 1.9F, y - h - kWall, x + 3.1F, y - h});
      l.openings.push_back({x + 1.9F, y + h, x + 3.1F, y + h + kWall});
    }
  }
  l.unknown = {
      {1.8F, 4.5F, 2.6F, 5.1F},      // in the start room, on the way to its door
      {25.0F, 9.0F, 25.6F, 9.6F},    // corridors: each leaves 1.4 m to pass
      {49.0F, 40.0F, 49.6F, 40.8F},  //
      {70.0F, 50.4F, 70.8F, 51.0F},  //
      {90.4F, 60.0F, 91.0F, 60.6F},  //
      {93.0F, 89.0F, 93.6F, 89.6F},  //
      {97.1F, 94.0F, 97.9F, 94.6F},  // in the goal room
      {32.0F, 30.9F, 32.8F, 31.3F},  // closes a door off the route
  };
  l.start = core::Pose2{core::Vec2{2.5F, 2.5F}, core::deg_to_rad(90.0F)};
  l.goal = core::Vec2{97.5F, 97.5F};
  TruthPlanner planner;
  return detail::assemble(std::move(l), planner, body);
}

}  // namespace fastnav::scenarios
