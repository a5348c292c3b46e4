#pragma once
// What a composition root (targets/) hands the tool: a clock and a way to open a robot from
// its address. The tool sees only hal interfaces, so it cannot tell a robot from a simulator.
#include <functional>
#include <memory>
#include <string>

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

struct Platform {
  const hal::Clock* clock = nullptr;
  /// Opens `address` ("tcp:HOST:PORT", "serial:DEVICE[@BAUD]", ...); does not connect yet.
  std::function<OpenedRobot(const std::string& address)> open_robot;
  /// Sleeps on the platform's clock (the tool's loops pace themselves with it).
  std::function<void(hal::Micros)> sleep;
};

}  // namespace fastnav::cli
