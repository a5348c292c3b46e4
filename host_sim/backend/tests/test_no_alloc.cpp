// The simulator's per-step work allocates nothing: the model's steps (motion, contact, sonar),
// the in-process backend's poll, and the emulator's service with SIPs and commands.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/pioneer/robot_table.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;

TEST_CASE("no allocation: model steps, including stall and sonar firing", "[alloc]") {
  const World world = World::room(8.0F, 6.0F, 0.1F);
  ModelParams p = model_params_for(pioneer::pioneer_2dx().robot);
  p.motors_enabled = true;
  p.odometry_noise_sigma = 0.01F;
  PioneerModel m(world, core::Pose2{{1.0F, 3.0F}, core::kPi}, p);
  std::array<SonarShot, kRingSonars> shots{};
  fastnav::test::start_counting();
  m.command_velocity(0.5F);
  m.command_turn_by(0.05F);  // HEAD/DHEAD work in the odometry frame
  for (int i = 0; i < 600; ++i) m.step(10 * hal::kMicrosPerMilli);  // ends stalled at the wall
  const std::size_t n = m.take_sonar(shots);
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(counts.total() == 0);
  CHECK(m.stalled_steps() > 0);
  CHECK(n > 0);
}

TEST_CASE("no allocation: SimulatedBase poll and commands", "[alloc]") {
  const World world = World::room(8.0F, 6.0F, 0.1F);
  SimulatedBase base(world, core::Pose2{world.centre_m(), 0.0F});
  base.connect(0);
  hal::RobotState s;
  fastnav::test::start_counting();
  for (int i = 0; i < 50; ++i) {
    base.set_velocity(0.3F, 0.2F);
    base.poll(s, 0);
  }
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(counts.total() == 0);
  CHECK(s.moving);
}

namespace {
/// A stream on fixed storage: reads the bytes given to it, drops what is written.
class FixedStream final : public hal::ByteStream {
 public:
  std::array<std::uint8_t, 4096> input{};
  std::size_t size = 0, pos = 0, written = 0;
  void push(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes) input[size++] = b;
  }
  hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros) noexcept override {
    std::size_t n = 0;
    while (n < buffer.size() && pos < size) buffer[n++] = input[pos++];
    return {n ? hal::IoStatus::ok : hal::IoStatus::timeout, n, 0};
  }
  hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros) noexcept override {
    written += data.size();
    return {hal::IoStatus::ok, data.size(), 0};
  }
};
}  // namespace

TEST_CASE("no allocation: emulator service with the handshake - commands and SIPs", "[alloc]") {
  const World world = World::room(8.0F, 6.0F, 0.1F);
  PioneerModel model(world, core::Pose2{world.centre_m(), 0.0F}, model_params_for(pioneer::pioneer_2dx().robot));
  FixedStream stream;
  RobotEmulator emulator(model, stream);
  for (std::uint8_t sync = 0; sync < 3; ++sync) stream.push(pioneer::encode_command(sync).view());
  stream.push(pioneer::encode_command(pioneer::Command::open, 1).view());
  stream.push(pioneer::encode_command(pioneer::Command::enable, 1).view());
  stream.push(pioneer::encode_command(pioneer::Command::config).view());
  stream.push(pioneer::encode_command(pioneer::Command::vel, 300).view());
  fastnav::test::start_counting();
  // 1.5 s: within the 2 s firmware watchdog, so the robot is still driving at the end.
  for (hal::Micros t = 0; t <= 1500 * hal::kMicrosPerMilli; t += 10 * hal::kMicrosPerMilli) {
    model.advance_to(t);
    emulator.service(t);
  }
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(counts.total() == 0);
  CHECK(emulator.counters().sips_sent >= 15);
  CHECK(model.moving());
  CHECK(stream.written > 15 * 40);
}
