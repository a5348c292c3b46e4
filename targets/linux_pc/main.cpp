// Composition root for a Linux PC: fastnav, the host tool, with every command. The Linux board
// (targets/linux_board) gives it the clock, the robot links, telemetry and the bridge; the
// in-process simulator of `sim` and the other offline commands is the host's own (host_sim).
#include <memory>
#include <utility>

#include "board.hpp"
#include "fastnav/cli/cli.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/host_sim/model/world.hpp"

namespace {

/// The in-process simulator as the tool's simulated robot: a copy of the world, the Pioneer
/// model and its RobotBase in simulated time.
class InProcessRobot final : public fastnav::cli::SimulatedRobot {
 public:
  InProcessRobot(fastnav::host_sim::World world, const fastnav::core::Pose2& start, std::uint64_t seed)
      : world_(std::move(world)), base_(world_, start, options(seed)) {}
  fastnav::hal::RobotBase& base() override { return base_; }
  fastnav::core::Pose2 true_pose() const override { return base_.model().true_pose(); }
  std::uint64_t contact_steps() const override { return base_.model().stalled_steps(); }

 private:
  static fastnav::host_sim::SimulatedBaseOptions options(std::uint64_t seed) {
    fastnav::host_sim::SimulatedBaseOptions o;
    o.model.seed = seed;
    return o;
  }
  fastnav::host_sim::World world_;
  fastnav::host_sim::SimulatedBase base_;
};

std::unique_ptr<fastnav::cli::SimulatedRobot> open_simulator(const fastnav::core::GridView& world,
                                                             const fastnav::core::GridFrame& frame,
                                                             const fastnav::core::Pose2& start, std::uint64_t seed) {
  using namespace fastnav;
  std::optional<host_sim::World> copy = host_sim::World::copy_of(world, frame);
  if (!copy) return nullptr;
  return std::make_unique<InProcessRobot>(std::move(*copy), start, seed);
}

}  // namespace

int main(int argc, char** argv) {
  fastnav::cli::Platform platform = fastnav::linux_board::platform();
  fastnav::linux_board::add_bridge_tools(platform);
  platform.open_simulator = open_simulator;
  platform.simulated_robot = fastnav::host_sim::SimulatedBaseOptions{}.model.robot;  // the model InProcessRobot runs
  fastnav::cli::Tool tool("fastnav", "fastnav: fast A* navigation for a Pioneer 2DX-class robot", std::move(platform));
  tool.add_host_commands();
  tool.add_robot_commands();
  return tool.run(argc, argv);
}
