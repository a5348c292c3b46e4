#pragma once
// The robot family's parameters, one entry per subclass ARIA ships a parameter file for
// (pioneer/ROBOT-PARAMS.md), and how a client picks one: by the SYNC2 reply's class and
// subclass, compared case-insensitively as ARIA does. Static data; nothing allocates.
#include <span>
#include <string_view>

#include "fastnav/pioneer/robot_params.hpp"

namespace fastnav::pioneer {

/// Every built-in model, in the order of ROBOT-PARAMS.md's table. O(1).
std::span<const RobotParams> robot_models() noexcept;

/// The built-in model of this subclass (case-insensitive), or nullptr. O(models).
const RobotParams* find_model(std::string_view subclass) noexcept;

/// The model a robot that names itself so in its SYNC2 reply is: its subclass's entry, if the
/// class matches too (both case-insensitive); nullptr otherwise (an unknown robot is never
/// taken for another). O(models).
const RobotParams* find_robot(std::string_view robot_class, std::string_view subclass) noexcept;

/// The Pioneer 2DX (p2dx.p): the paper's robot, and the simulator's default model.
const RobotParams& pioneer_2dx() noexcept;

/// ASCII case-insensitive equality. O(n).
bool same_name(std::string_view a, std::string_view b) noexcept;

}  // namespace fastnav::pioneer
