// Composition root for the robot's onboard computer (Arm Linux): fastnav-arm, the navigation
// controller. The robot commands (`run`, `probe`: app/cli, the host tool's own registration)
// on the Linux board (targets/linux_board: the clock, a Pioneer over serial, TCP or CAN, the
// telemetry sinks). No simulator, bridge or offline command: those are the host tool's.
#include <utility>

#include "board.hpp"
#include "fastnav/cli/cli.hpp"

int main(int argc, char** argv) {
  fastnav::cli::Tool tool("fastnav-arm", "fastnav-arm: the fastnav navigation controller for a Pioneer's onboard computer",
                          fastnav::linux_board::platform());
  tool.add_robot_commands();
  return tool.run(argc, argv);
}
