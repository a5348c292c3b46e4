#pragma once
// The in-process backend: a hal::RobotBase on the Pioneer model with a simulated clock, for
// fast, deterministic runs (`fastnav sim`). poll() advances the simulation by one SIP period
// and reports the state a Pioneer client builds from that SIP: the SIP is encoded in the
// model's units and read back by the client's own SipInterpreter, so odometry, wheel speeds and
// sonar ranges are quantised exactly as on a link. Like a real backend it stops the robot
// itself when its command stream goes stale.
#include <cstdint>
#include <string>

#include "fastnav/hal/robot_base.hpp"
#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/host_sim/sim_clock.hpp"
#include "fastnav/pioneer/odometry.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::host_sim {

struct SimulatedBaseOptions {
  /// The robot's model: its factors, names, body, ring and limits (the 2DX by default).
  pioneer::RobotParams robot = pioneer::pioneer_2dx();
  /// The simulation's parameters; its body, ring and limits are `robot`'s (set by the base).
  ModelParams model = model_params_for(pioneer::pioneer_2dx().robot);
  hal::Micros sip_period_us = 100 * hal::kMicrosPerMilli;  ///< one poll() = one SIP
  hal::Micros substep_us = 10 * hal::kMicrosPerMilli;      ///< fixed model step
  /// Without set_velocity()/stop() for this long the backend stops the robot.
  hal::Micros command_timeout_us = 500 * hal::kMicrosPerMilli;
  std::string name = "fastnav-sim";  ///< reported as the robot's name (class and subclass: `robot`'s)
};

class SimulatedBase final : public hal::RobotBase {
 public:
  /// `world` must outlive the base. The robot starts at `start` (true pose), odometry 0.
  SimulatedBase(const World& world, const core::Pose2& start, const SimulatedBaseOptions& options = {});

  /// Always succeeds at once (no time passes); enables the motors, as a client's handshake does.
  hal::BaseStatus connect(hal::Micros timeout_us) override;
  /// ENABLE 1/0. not_connected before connect(). O(1).
  hal::BaseStatus enable_motors(bool on) override;
  /// VEL + RVEL, clamped by the model to its limits; restarts the command watchdog. O(1).
  hal::BaseStatus set_velocity(float v_mps, float w_radps) override;
  /// STOP; restarts the command watchdog. O(1).
  hal::BaseStatus stop() override;
  /// E_STOP, then motors off. O(1).
  hal::BaseStatus emergency_stop() override;
  /// Advances the simulation by one SIP period (in fixed substeps) and copies out the new
  /// state; `wait_us` is not needed (the update is always ready) and is ignored. ok, or
  /// not_connected. O(substeps x model step); allocates nothing.
  hal::BaseStatus poll(hal::RobotState& state, hal::Micros wait_us) override;
  hal::RobotIdentity identity() const override;
  core::RobotDescription description() const override { return options_.model.robot; }
  /// Stops the robot, motors off; poll() then reports not_connected. O(1).
  void disconnect() override;

  /// The simulated clock (advanced by poll()). O(1).
  const hal::Clock& clock() const noexcept { return clock_; }
  PioneerModel& model() noexcept { return model_; }
  const PioneerModel& model() const noexcept { return model_; }
  /// Times the command watchdog stopped the robot. O(1).
  std::uint32_t watchdog_trips() const noexcept { return watchdog_trips_; }

 private:
  void check_command_watchdog() noexcept;
  void publish() noexcept;

  PioneerModel model_;
  SimClock clock_;
  SimulatedBaseOptions options_;
  bool connected_ = false;
  hal::Micros last_command_us_ = 0;
  bool watchdog_tripped_ = false;
  std::uint32_t watchdog_trips_ = 0;
  hal::RobotState state_{};
  pioneer::SipInterpreter interpreter_{};
};

}  // namespace fastnav::host_sim
