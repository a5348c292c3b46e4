#include "board.hpp"

#include <unistd.h>

#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav/posix/clock.hpp"
#include "links.hpp"

namespace fastnav::linux_board {

const hal::Clock& clock() {
  static const posix::MonotonicClock monotonic;
  return monotonic;
}

cli::Platform platform() {
  cli::Platform p;
  p.clock = &clock();
  p.open_robot = [](const std::string& address, const cli::RobotChoice& choice) {
    return open_pioneer(address, choice, clock());
  };
  p.robot_model = [](const std::string& name) -> std::optional<core::RobotDescription> {
    const pioneer::RobotParams* params = pioneer::find_model(name);
    if (params == nullptr) return std::nullopt;
    return params->robot;
  };
  p.sleep = [](hal::Micros us) { posix::sleep_us(us); };
  p.open_telemetry_sink = [](const cli::TelemetrySinkRequest& r) { return open_telemetry_sink(r, clock()); };
  p.stderr_is_terminal = [] { return isatty(STDERR_FILENO) == 1; };
  return p;
}

}  // namespace fastnav::linux_board
