// The forward sonar model and the geometry under it, on hand-built worlds.
#include <catch2/catch.hpp>

#include <cmath>

#include "front_ring.hpp"
#include "fastnav/core/sonar.hpp"

using namespace fastnav::core;

namespace {
Grid<64, 64> world;
const GridFrame frame{0.1F, Vec2::Zero()};  // 10 cm cells, origin at the top-left corner

void empty_room(std::int32_t w, std::int32_t h) { REQUIRE(world.resize(w, h, cost::free_space) == GridStatus::ok); }
void wall_at_column(std::int32_t x) {
  for (std::int32_t y = 0; y < world.height(); ++y) world.set({x, y}, cost::lethal);
}
Pose2 at(float x, float y, float heading_deg) { return Pose2{Vec2{x, y}, deg_to_rad(heading_deg)}; }
}  // namespace

TEST_CASE("geometry: poses compose, angles wrap, frames map cells") {
  CHECK(wrap_angle(3.0F * kPi) == Approx(-kPi).margin(1e-5));
  CHECK(wrap_angle(-0.5F) == Approx(-0.5F));
  CHECK(wrap_angle(2.0F * kPi + 0.25F) == Approx(0.25F).margin(1e-5));
  const Pose2 robot = at(1.0F, 2.0F, 90.0F);
  const Vec2 p = apply(robot, Vec2{0.5F, 0.0F});  // half a metre ahead of a robot facing +y
  CHECK(p.x() == Approx(1.0F).margin(1e-6));
  CHECK(p.y() == Approx(2.5F));
  const Pose2 sensor = compose(robot, test::front_ring()[0].pose());  // the left-most sonar
  CHECK(sensor.position.x() == Approx(1.0F - 0.136F));
  CHECK(sensor.position.y() == Approx(2.0F + 0.069F));
  CHECK(std::fabs(wrap_angle(sensor.heading - kPi)) < 1e-5F);  // facing -x, the robot's left
  CHECK(frame.cell_of(Vec2{0.25F, 1.99F}) == CellXY{2, 19});
  CHECK(frame.center_of({2, 19}).x() == Approx(0.25F));
}

TEST_CASE("geometry: the Pioneer 2DX front ring is the one in PROTOCOL.md") {
  const float expected[8][3] = {{69, 136, 90},  {114, 119, 50},  {148, 78, 30},   {166, 27, 10},
                                {166, -27, -10}, {148, -78, -30}, {114, -119, -50}, {69, -136, -90}};
  for (std::size_t i = 0; i < 8; ++i) {
    CHECK(test::front_ring()[i].x_m * 1000.0F == Approx(expected[i][0]));
    CHECK(test::front_ring()[i].y_m * 1000.0F == Approx(expected[i][1]));
    CHECK(test::front_ring()[i].heading_rad == Approx(deg_to_rad(expected[i][2])));
  }
}

TEST_CASE("sonar: a wall straight ahead reads its distance") {
  empty_room(60, 40);
  wall_at_column(30);  // its face is at x = 3.0 m
  SonarParams p;
  const SonarReading r = cast_sonar(world.view(), frame, at(0.55F, 2.05F, 0.0F), p);
  REQUIRE(r.echo);
  CHECK(r.range_m == Approx(2.45F).margin(1e-5));
}

TEST_CASE("sonar: a wall at an angle reads the nearest point inside the cone") {
  empty_room(60, 60);
  wall_at_column(30);
  SonarParams p;
  // Facing 40 deg off the wall's normal: the cone's nearer edge is 27.5 deg off it, so the
  // range is about 2.45 / cos(27.5 deg) = 2.76 m (to within the cell the edge falls in).
  const SonarReading r = cast_sonar(world.view(), frame, at(0.55F, 3.05F, 40.0F), p);
  REQUIRE(r.echo);
  CHECK(r.range_m == Approx(2.45F / std::cos(deg_to_rad(27.5F))).margin(0.12));
  CHECK(r.range_m > 2.6F);
}

TEST_CASE("sonar: a beam that misses reads max range without an echo") {
  empty_room(60, 60);
  world.set({40, 10}, cost::lethal);  // 45 deg off the beam, well outside a 12.5 deg half-cone
  SonarParams p;
  SonarReading r = cast_sonar(world.view(), frame, at(1.05F, 4.05F, 0.0F), p);
  CHECK_FALSE(r.echo);
  CHECK(r.range_m == p.max_range_m);
  // The same box ahead but past the maximum range: still nothing.
  world.set({40, 10}, cost::free_space);
  world.set({59, 40}, cost::lethal);
  p.max_range_m = 2.0F;
  r = cast_sonar(world.view(), frame, at(1.05F, 4.05F, 0.0F), p);
  CHECK_FALSE(r.echo);
  CHECK(r.range_m == 2.0F);
  // Unknown and cost-level cells are not obstacles to the world model; only lethal ones echo.
  world.set({30, 40}, cost::unknown);
  world.set({31, 40}, 200);
  CHECK_FALSE(cast_sonar(world.view(), frame, at(1.05F, 4.05F, 0.0F), p).echo);
}

TEST_CASE("sonar: a box appears in the beam and disappears again") {
  empty_room(60, 60);
  const Pose2 sensor = at(0.55F, 3.05F, 0.0F);
  SonarParams p;
  CHECK_FALSE(cast_sonar(world.view(), frame, sensor, p).echo);
  for (std::int32_t y = 29; y <= 31; ++y) world.set({20, y}, cost::lethal);
  const SonarReading r = cast_sonar(world.view(), frame, sensor, p);
  REQUIRE(r.echo);
  CHECK(r.range_m == Approx(1.45F).margin(1e-5));
  for (std::int32_t y = 29; y <= 31; ++y) world.set({20, y}, cost::free_space);
  CHECK_FALSE(cast_sonar(world.view(), frame, sensor, p).echo);
}

TEST_CASE("sonar: echoes closer than the minimum range read as the minimum") {
  empty_room(20, 20);
  world.set({6, 5}, cost::lethal);
  SonarParams p;
  const SonarReading r = cast_sonar(world.view(), frame, at(0.58F, 0.55F, 0.0F), p);
  REQUIRE(r.echo);
  CHECK(r.range_m == p.min_range_m);
}

TEST_CASE("sonar: noise and dropouts are deterministic for a seed and have the asked statistics") {
  empty_room(60, 40);
  wall_at_column(30);
  SonarParams p;
  p.noise_sigma_m = 0.03F;
  p.dropout_probability = 0.25F;
  const Pose2 sensor = at(0.55F, 2.05F, 0.0F);
  Random a(7), b(7), c(8);
  int lost = 0, n = 0, differ = 0;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 4000; ++i) {
    const SonarReading ra = simulate_sonar(world.view(), frame, sensor, p, a);
    const SonarReading rb = simulate_sonar(world.view(), frame, sensor, p, b);
    const SonarReading rc = simulate_sonar(world.view(), frame, sensor, p, c);
    REQUIRE(ra.range_m == rb.range_m);
    REQUIRE(ra.echo == rb.echo);
    differ += ra.range_m != rc.range_m;
    if (!ra.echo) {
      ++lost;
      CHECK(ra.range_m == p.max_range_m);
      continue;
    }
    const double e = static_cast<double>(ra.range_m) - 2.45;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  CHECK(differ > 3000);  // another seed, another sequence
  CHECK(static_cast<double>(lost) / 4000.0 == Approx(0.25).margin(0.02));
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::fabs(mean) < 0.003);
  CHECK(sigma == Approx(0.03).margin(0.003));
}

TEST_CASE("sonar: a max-range reading stays a max-range reading under noise") {
  empty_room(60, 40);
  SonarParams p;
  Random rng(3);
  for (int i = 0; i < 100; ++i) {
    const SonarReading r = simulate_sonar(world.view(), frame, at(0.55F, 2.05F, 0.0F), p, rng);
    REQUIRE_FALSE(r.echo);
    REQUIRE(r.range_m == p.max_range_m);
  }
}

TEST_CASE("sonar: a pose that is not a number, or far outside the map, hears nothing") {
  empty_room(20, 20);
  wall_at_column(10);
  SonarParams p;
  const float nan = std::nanf("");
  CHECK_FALSE(cast_sonar(world.view(), frame, Pose2{Vec2{nan, 1.0F}, 0.0F}, p).echo);
  CHECK_FALSE(cast_sonar(world.view(), frame, Pose2{Vec2{1.0F, 1.0F}, nan}, p).echo);
  CHECK_FALSE(cast_sonar(world.view(), frame, Pose2{Vec2{1e20F, -1e20F}, 0.0F}, p).echo);
  CHECK(frame.cell_of(Vec2{nan, 1e30F}) == CellXY{-(1 << 30), 1 << 30});
  p.max_range_m = nan;
  CHECK_FALSE(cast_sonar(world.view(), frame, Pose2{Vec2{0.5F, 0.5F}, 0.0F}, p).echo);
}
