#pragma once
// The Pioneer backend as the tool's robot: the parameters the user chose, the base, and the
// reports the tool prints (model, CONFIG, the newest error). Shared by the Linux targets.
#include <memory>
#include <optional>
#include <string>

#include "fastnav/cli/platform.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"

namespace fastnav::linux_board {

/// The base configuration for `choice` (the named model, the parameter file's text), or
/// nothing with `out.error` set and `out.bad_address` (a usage error: exit 2).
std::optional<pioneer::BaseConfig> base_config(const cli::RobotChoice& choice, cli::OpenedRobot& out);

/// Puts `base` into `out` with its model report and newest error.
void attach(cli::OpenedRobot& out, std::unique_ptr<pioneer::PioneerBase> base, const cli::RobotChoice& choice);

}  // namespace fastnav::linux_board
