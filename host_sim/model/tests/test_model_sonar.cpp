#include <catch2/catch.hpp>
#include <array>

#include "model_rig.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;

namespace {
const World& cluttered() {
  static const World w = [] {
    World room = World::room(8.0F, 6.0F, 0.1F);
    for (std::int32_t y = 20; y < 26; ++y) room.grid().set({45, y}, core::cost::lethal);  // a post
    return room;
  }();
  return w;
}

// A 2DX with its front ring only (numbers 0..7), as the paper's robot.
ModelParams noiseless() {
  ModelParams p = motors_on();
  p.sonar.noise_sigma_m = 0.0F;
  p.robot.sonars.count = 8;
  return p;
}
}  // namespace

TEST_CASE("sonar: each reading is core::cast_sonar from its ring mount (noise off)", "[model][sonar]") {
  const core::Pose2 pose{{3.3F, 2.4F}, 0.3F};
  PioneerModel m(cluttered(), pose, noiseless());
  run_for(m, 0.32F);  // eight firings: the whole ring
  std::array<SonarShot, 8> shots{};
  REQUIRE(m.take_sonar(shots) == 8);
  for (std::size_t i = 0; i < 8; ++i) {
    INFO("sonar " << i);
    CHECK(shots[i].number == i);
    const core::Pose2 sensor = core::compose(pose, pioneer::pioneer_2dx().robot.sonars.units[i].pose());
    const core::SonarReading truth = core::cast_sonar(cluttered().view(), cluttered().frame(), sensor, m.params().sonar);
    CHECK(shots[i].reading.range_m == truth.range_m);
    CHECK(shots[i].reading.echo == truth.echo);
  }
  CHECK(shots[4].reading.range_m < 1.5F);  // sonar 4 (10 deg right of ahead) hears the post
}

TEST_CASE("sonar: one firing every SONARCYCLE - in ring order - collected until taken", "[model][sonar]") {
  PioneerModel m(cluttered(), core::Pose2{{2.0F, 3.0F}, 0.0F}, noiseless());
  std::array<SonarShot, 8> shots{};
  run_for(m, 0.03F);
  CHECK(m.take_sonar(shots) == 0);
  run_for(m, 0.07F);  // t = 100 ms: fired at 40 and 80
  REQUIRE(m.take_sonar(shots) == 2);
  CHECK(shots[0].number == 0);
  CHECK(shots[1].number == 1);
  run_for(m, 0.1F);  // t = 200 ms: 120, 160, 200
  REQUIRE(m.take_sonar(shots) == 3);
  CHECK(shots[0].number == 2);
  CHECK(shots[2].number == 4);
  m.set_sonar_cycle_us(20 * kMicrosPerMilli);  // SONARCYCLE 20
  run_for(m, 0.1F);
  CHECK(m.take_sonar(shots) == 5);
  // A sonar fired twice before the take appears once, with its newer reading.
  run_for(m, 0.4F);
  CHECK(m.take_sonar(shots) == 8);
}

TEST_CASE("sonar: SONAR 0 stops the firing and SONAR 1 resumes it", "[model][sonar]") {
  PioneerModel m(cluttered(), core::Pose2{{2.0F, 3.0F}, 0.0F}, noiseless());
  std::array<SonarShot, 8> shots{};
  m.set_sonar_enabled(false);
  run_for(m, 1.0F);
  CHECK(m.take_sonar(shots) == 0);
  m.set_sonar_enabled(true);
  run_for(m, 0.1F);
  CHECK(m.take_sonar(shots) >= 2);
}

TEST_CASE("sonar: the noise is seeded", "[model][sonar]") {
  auto ranges = [](std::uint64_t seed) {
    ModelParams p = motors_on();
    p.robot.sonars.count = 8;
    p.seed = seed;
    PioneerModel m(cluttered(), core::Pose2{{3.3F, 2.4F}, 0.3F}, p);
    run_for(m, 0.32F);
    std::array<SonarShot, 8> shots{};
    m.take_sonar(shots);
    std::array<float, 8> r{};
    for (std::size_t i = 0; i < 8; ++i) r[i] = shots[i].reading.range_m;
    return r;
  };
  CHECK(ranges(3) == ranges(3));
  CHECK(ranges(3) != ranges(4));
}

TEST_CASE("sonar: a ring of several arrays fires one sonar of each bank of eight per cycle", "[model][sonar]") {
  ModelParams p = motors_on();  // the 2DX with its rear ring: 16 sonars, two arrays
  p.sonar.noise_sigma_m = 0.0F;
  REQUIRE(p.robot.sonars.count == 16);
  const core::Pose2 pose{{3.3F, 2.4F}, 0.3F};
  PioneerModel m(cluttered(), pose, p);
  run_for(m, 0.1F);  // fired at 40 and 80 ms: 0 and 8, then 1 and 9
  std::array<SonarShot, 32> shots{};
  REQUIRE(m.take_sonar(shots) == 4);
  CHECK(shots[0].number == 0);
  CHECK(shots[1].number == 8);
  CHECK(shots[2].number == 1);
  CHECK(shots[3].number == 9);
  run_for(m, 0.22F);  // the whole ring by 320 ms
  REQUIRE(m.take_sonar(shots) == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    const core::SonarMount& mount = p.robot.sonars.units[shots[i].number];  // the robot stands still
    const core::SonarReading truth =
        core::cast_sonar(cluttered().view(), cluttered().frame(), core::compose(pose, mount.pose()), m.params().sonar);
    CHECK(shots[i].reading.range_m == truth.range_m);
  }
}

TEST_CASE("sonar: numbers without a transducer never fire (powerbot's placeholders)", "[model][sonar]") {
  ModelParams p = model_params_for(pioneer::find_model("powerbot")->robot);
  p.motors_enabled = true;
  PioneerModel m(cluttered(), core::Pose2{{3.0F, 3.0F}, 0.0F}, p);
  run_for(m, 2.0F);
  std::array<SonarShot, 32> shots{};
  const std::size_t n = m.take_sonar(shots);
  CHECK(n == 28);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(shots[i].number != 7);
    CHECK(shots[i].number != 15);
    CHECK(shots[i].number != 23);
  }
}
