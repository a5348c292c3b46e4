#pragma once
// The Pioneer 2DX's front sonar ring (numbers 0..7 of its model in the robot table), the
// ring the core's sonar tests place their sensors on, and its body, the one they drive.
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav_test/p2dx_body.hpp"

namespace fastnav::core::test {

inline std::span<const SonarMount> front_ring() { return pioneer::pioneer_2dx().robot.sonars.mounts().first(8); }
using fastnav::test::p2dx_body;

}  // namespace fastnav::core::test
