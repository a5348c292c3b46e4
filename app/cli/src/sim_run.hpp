#pragma once
// One `fastnav sim` run: a scenario, the in-process simulator, the navigator, and what the
// simulator's ground truth says of the run (collisions, clearance) beside the navigator's report.
#include <cstdint>
#include <string>

#include "fastnav/cli/platform.hpp"
#include "fastnav/navigator/navigator.hpp"
#include "fastnav/scenarios/scenario.hpp"

namespace fastnav::cli {

struct SimOutcome {
  nav::NavReport report;
  bool arrived = false;
  bool unreachable = false;
  std::uint32_t collisions = 0;     ///< contact episodes in the ground truth
  double min_clearance_m = 0.0;     ///< closest the robot's edge came to a true obstacle
  double final_goal_error_m = 0.0;  ///< true distance to the goal at the end
  std::string profile;
};

struct SimRunOptions {
  nav::Profile profile;
  std::uint64_t seed = 1;  ///< sonar noise of the simulator
  bool trace = false;      ///< print the navigator's events to stderr
};

/// Runs the navigator on the scenario to the end, on the platform's simulator. `occupancy_out`, when given, receives the
/// navigator's sensed map for a picture (the navigator is kept alive through `keep`).
SimOutcome run_scenario(const Platform& platform, const scenarios::Scenario& scenario, const SimRunOptions& options,
                        std::unique_ptr<nav::Navigator>* keep = nullptr);

}  // namespace fastnav::cli
