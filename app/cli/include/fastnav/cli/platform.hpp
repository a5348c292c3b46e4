#pragma once
// What a composition root (targets/) hands the tool: a clock and a way to open a robot from
// its address. The tool sees only hal interfaces, so it cannot tell a robot from a simulator.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::cli {

struct OpenedRobot {
  std::unique_ptr<hal::RobotBase> base;  ///< null on error
  std::string error;                     ///< why not, one line
  bool bad_address = false;              ///< the address itself is malformed (a usage error)
  /// Link diagnostics for the probe (counters of the backend), or empty.
  std::function<std::string()> diagnostics;
};

/// A simulated robot: the robot base the controller drives, and the simulator's ground truth
/// that only a test harness may look at (the controller never does).
class SimulatedRobot {
 public:
  virtual ~SimulatedRobot() = default;
  virtual hal::RobotBase& base() = 0;
  virtual core::Pose2 true_pose() const = 0;
  /// Simulation steps in which the robot was in contact with an obstacle, so far.
  virtual std::uint64_t contact_steps() const = 0;
};

struct Platform {
  const hal::Clock* clock = nullptr;
  /// Opens `address` ("tcp:HOST:PORT", "serial:DEVICE[@BAUD]", ...); does not connect yet.
  std::function<OpenedRobot(const std::string& address)> open_robot;
  /// Builds a simulated robot in `world` (lethal cells are obstacles) at `start`, its sonar
  /// noise drawn from `seed`; simulated time, as fast as the CPU allows. Null if unavailable.
  std::function<std::unique_ptr<SimulatedRobot>(const core::GridView& world, const core::GridFrame& frame,
                                                const core::Pose2& start, std::uint64_t seed)>
      open_simulator;
  /// Sleeps on the platform's clock (the tool's loops pace themselves with it).
  std::function<void(hal::Micros)> sleep;
};

}  // namespace fastnav::cli
