// fastnav scenario: a built-in scenario described (size, start, goal, whether the truth lets
// the robot through) and its maps written to files, so a robot, the firmware (`fastnav mcu
// upload`) or another tool can be given exactly what `fastnav sim` drives.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

#include "commands.hpp"
#include "fastnav/maps/core_grid.hpp"
#include "fastnav/maps/map_writers.hpp"
#include "fastnav/scenarios/scenario.hpp"

namespace fastnav::cli {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

/// Writes `grid` to `path` as a ROS map (YAML + PGM: the frame travels with it); "" on success.
std::string write_map(const std::string& path, const scenarios::MapGrid& grid, const core::GridFrame& frame) {
  return maps::write_ros_map(path, maps::to_grid_map(grid.view()), maps::map_frame(frame));
}

}  // namespace

int scenario_command(const ScenarioArgs& a, const Platform& platform) {
  const core::RobotBody& body = platform.simulated_robot->body;  // as fastnav sim builds them
  auto made = scenarios::make_scenario(a.name, a.obstacles, a.seed, body);
  if (!made.ok()) {
    std::fprintf(stderr, "fastnav scenario: %s\n", made.error.c_str());
    return 2;
  }
  const scenarios::Scenario& s = *made.scenario;
  for (const auto& [path, grid, what] : {std::tuple{a.write_known, s.known.get(), "--write-known"},
                                         std::tuple{a.write_truth, s.world.get(), "--write-truth"}}) {
    if (path.empty()) continue;
    if (const std::string error = write_map(path, *grid, s.frame); !error.empty()) {
      std::fprintf(stderr, "fastnav scenario: %s: %s\n", what, error.c_str());
      return 1;
    }
  }
  const double heading_deg = static_cast<double>(s.start.heading) * kDegreesPerRadian;
  if (a.json) {
    const nlohmann::json j = {{"scenario", s.name},
                              {"seed", a.seed},
                              {"obstacles", a.obstacles},
                              {"width", s.known->width()},
                              {"height", s.known->height()},
                              {"resolution_m", s.frame.resolution_m},
                              {"origin_x_m", s.frame.origin_m.x()},
                              {"origin_y_m", s.frame.origin_m.y()},
                              {"start_x_m", s.start.position.x()},
                              {"start_y_m", s.start.position.y()},
                              {"start_heading_deg", heading_deg},
                              {"goal_x_m", s.goal.x()},
                              {"goal_y_m", s.goal.y()},
                              {"unknown_obstacles", s.unknown_obstacles.size()},
                              {"goal_reachable_in_truth", s.goal_reachable_in_truth},
                              {"truth_path_length_m", s.truth_path_length_m}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s: %d x %d cells of %.2f m; start (%.2f, %.2f) heading %.0f deg, goal (%.2f, %.2f); %zu unknown "
                "obstacles; the goal is %s in the truth",
                s.name.c_str(), s.known->width(), s.known->height(), static_cast<double>(s.frame.resolution_m),
                static_cast<double>(s.start.position.x()), static_cast<double>(s.start.position.y()), heading_deg,
                static_cast<double>(s.goal.x()), static_cast<double>(s.goal.y()), s.unknown_obstacles.size(),
                s.goal_reachable_in_truth ? "reachable" : "unreachable");
    if (s.goal_reachable_in_truth) std::printf(" (shortest way %.2f m)", s.truth_path_length_m);
    std::printf("\n");
  }
  return 0;
}

}  // namespace fastnav::cli
