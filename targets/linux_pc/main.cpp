// Composition root for a Linux PC: the fastnav tool with the host backends. The tool sees
// only hal interfaces; this file is the one place that knows they are POSIX and Pioneer.
#include <memory>
#include <string>

#include "fastnav/cli/cli.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/host_sim/world.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/robot_address.hpp"

namespace {

constexpr fastnav::hal::Micros kTcpConnectTimeout = 3 * fastnav::hal::kMicrosPerSecond;

fastnav::cli::OpenedRobot open_pioneer(const std::string& text, const fastnav::hal::Clock& clock) {
  using namespace fastnav;
  cli::OpenedRobot out;
  auto address = posix::parse_robot_address(text);
  if (!address) {
    out.error = address.error();
    out.bad_address = true;
    return out;
  }
  const posix::RobotAddress where = address.value();
  pioneer::LinkOpener opener = [where]() -> pioneer::OpenedLink {
    auto link = posix::open_robot_link(where, kTcpConnectTimeout);
    if (!link) return {nullptr, link.error()};
    return {std::move(link).value(), {}};
  };
  pioneer::BaseConfig config;
  // ARIA's radio-modem string: harmless for a robot (it skips bytes before a header) and
  // needed by the serial-to-radio bridges some Pioneers carry.
  config.session.send_modem_preamble = std::holds_alternative<posix::SerialAddress>(where);
  auto base = std::make_unique<pioneer::PioneerBase>(std::move(opener), clock, config);
  pioneer::PioneerBase* raw = base.get();
  out.diagnostics = [raw] {
    const pioneer::BaseHealth h = raw->health();
    std::string d = "faults " + std::to_string(h.faults) + ", reconnects " + std::to_string(h.reconnects) +
                    ", bad checksums " + std::to_string(h.reader.bad_checksums) + ", junk bytes " +
                    std::to_string(h.reader.junk_bytes) + ", pulses " + std::to_string(h.session.pulses_sent) +
                    ", watchdog stops " + std::to_string(h.session.watchdog_stops);
    if (!h.last_error.empty()) d += ", last error: " + h.last_error;
    return d;
  };
  out.base = std::move(base);
  return out;
}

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
  auto grid = std::make_unique<host_sim::WorldGrid>();
  if (grid->resize(world.width, world.height) != core::GridStatus::ok) return nullptr;
  for (std::int32_t y = 0; y < world.height; ++y)
    for (std::int32_t x = 0; x < world.width; ++x) grid->set({x, y}, world.at({x, y}));
  return std::make_unique<InProcessRobot>(host_sim::World(std::move(grid), frame), start, seed);
}

}  // namespace

int main(int argc, char** argv) {
  static const fastnav::posix::MonotonicClock clock;
  fastnav::cli::Platform platform;
  platform.clock = &clock;
  platform.open_robot = [](const std::string& address) { return open_pioneer(address, clock); };
  platform.sleep = [](fastnav::hal::Micros us) { fastnav::posix::sleep_us(us); };
  platform.open_simulator = open_simulator;
  return fastnav::cli::run(argc, argv, platform);
}
