#pragma once
// The options every robot command takes to say which parameters the robot link decodes with.
#include <CLI/CLI.hpp>

#include "fastnav/cli/platform.hpp"

namespace fastnav::cli {

/// Adds `--robot-model NAME` and `--robot-params FILE` to `command`, filling `choice`.
void add_robot_choice(CLI::App& command, RobotChoice& choice);
/// Every option of the robot link: add_robot_choice's and `--connect-timeout S`.
void add_robot_link_options(CLI::App& command, RobotChoice& choice);

}  // namespace fastnav::cli
