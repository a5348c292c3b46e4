#pragma once
// The Pioneer 2DX's body from the robot table (radius 0.25 m, width 0.425 m): the body the
// tests drive and build scenarios for, so no test writes the robot's size again. A test that
// includes it links the table (fastnav::pioneer_protocol, or hal/pioneer/src/robot_table.cpp).
#include "fastnav/core/robot.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::test {

inline const core::RobotBody& p2dx_body() { return pioneer::pioneer_2dx().robot.body; }

}  // namespace fastnav::test
