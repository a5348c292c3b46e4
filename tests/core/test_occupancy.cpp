// The inverse sonar model and the occupancy grid, on hand-built worlds (forward model readings).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "fastnav/core/occupancy.hpp"

using namespace fastnav::core;

namespace {
Grid<64, 64> world;
OccupancyGrid<64, 64> occupancy;
CellList<4096> changes;
const GridFrame frame{0.1F, Vec2::Zero()};
const SonarParams sonar{};  // 12.5 deg half-cone, 0.1 to 5 m

void room(std::int32_t w, std::int32_t h) {
  REQUIRE(world.resize(w, h, cost::free_space) == GridStatus::ok);
  REQUIRE(occupancy.reset(w, h));
}
void wall_at_column(std::int32_t x, Cost c = cost::lethal) {
  for (std::int32_t y = 0; y < world.height(); ++y) world.set({x, y}, c);
}
// One reading of the forward model integrated into the grid; returns the changed cells.
CellSpan look(const Pose2& sensor) {
  CellSpan span = changes.span();
  const SonarReading r = cast_sonar(world.view(), frame, sensor, sonar);
  occupancy.integrate(frame, sensor, r, sonar, span);
  return span;
}
const Pose2 kFacingWall{Vec2{0.55F, 2.05F}, 0.0F};  // the wall's face 2.45 m ahead
std::size_t count(CellState s) {
  std::size_t n = 0;
  for (std::int32_t y = 0; y < occupancy.height(); ++y)
    for (std::int32_t x = 0; x < occupancy.width(); ++x) n += occupancy.state({x, y}) == s;
  return n;
}
}  // namespace

TEST_CASE("occupancy: a wall at a known distance is marked, the space before it cleared") {
  room(60, 40);
  wall_at_column(30);
  look(kFacingWall);
  CHECK(occupancy.state({30, 20}) == CellState::unknown);  // one echo (0.9 nat) is not yet certain
  look(kFacingWall);
  CHECK(occupancy.state({30, 20}) == CellState::occupied);
  look(kFacingWall);
  for (std::int32_t x = 6; x < 29; ++x) CHECK(occupancy.state({x, 20}) == CellState::free_space);
  CHECK(occupancy.state({31, 20}) == CellState::unknown);  // behind the wall: never seen
  CHECK(occupancy.log_odds({31, 20}) == 0);
  CHECK(occupancy.state({20, 5}) == CellState::unknown);   // outside the cone
  // Only cells of the wall are marked, and only within the cone's width on it.
  for (std::int32_t y = 0; y < 40; ++y)
    for (std::int32_t x = 0; x < 60; ++x)
      if (occupancy.state({x, y}) == CellState::occupied) {
        CHECK(x == 30);
        CHECK(std::abs(y - 20) <= 6);  // 2.5 m * tan(12.5 deg) = 0.55 m
      }
}

TEST_CASE("occupancy: a certain obstacle is cleared, and marked again, within bounded readings") {
  room(60, 40);
  wall_at_column(30);
  for (int i = 0; i < 20; ++i) look(kFacingWall);
  REQUIRE(occupancy.log_odds({30, 20}) == occupancy.model().clamp_max);
  wall_at_column(30, cost::free_space);  // the obstacle is taken away
  const InverseSonarModel& m = occupancy.model();
  const int clear_bound = (m.clamp_max - m.free_at + (-m.miss) - 1) / (-m.miss);  // 10 passes on the axis
  int passes = 0;
  while (occupancy.state({30, 20}) != CellState::free_space && passes < 100) {
    look(kFacingWall);
    ++passes;
  }
  CHECK(passes <= clear_bound);
  for (int i = 0; i < 20; ++i) look(kFacingWall);
  REQUIRE(occupancy.log_odds({30, 20}) == m.clamp_min);
  wall_at_column(30);  // and back
  const int mark_bound = (m.occupied_at - m.clamp_min + m.hit - 1) / m.hit;  // 5 echoes
  int echoes = 0;
  while (occupancy.state({30, 20}) != CellState::occupied && echoes < 100) {
    look(kFacingWall);
    ++echoes;
  }
  CHECK(echoes <= mark_bound);
}

TEST_CASE("occupancy: max-range readings clear but never leave a ghost obstacle") {
  room(60, 60);
  Random rng(5);
  SonarParams lossy = sonar;
  lossy.dropout_probability = 1.0F;  // every echo lost: the wall is there but never heard
  wall_at_column(45);
  for (int i = 0; i < 500; ++i) {
    const Pose2 sensor{Vec2{0.5F + 3.5F * rng.uniform(), 0.5F + 5.0F * rng.uniform()}, 6.283F * rng.uniform()};
    CellSpan span = changes.span();
    const SonarReading r = simulate_sonar(world.view(), frame, sensor, lossy, rng);
    REQUIRE_FALSE(r.echo);
    occupancy.integrate(frame, sensor, r, lossy, span);
  }
  CHECK(count(CellState::occupied) == 0);
  CHECK(count(CellState::free_space) > 1000);
}

TEST_CASE("occupancy: the change list names exactly the cells whose state changed") {
  room(60, 40);
  wall_at_column(30);
  std::vector<CellState> before(60 * 40);
  for (int reading = 0; reading < 4; ++reading) {
    for (std::int32_t y = 0; y < 40; ++y)
      for (std::int32_t x = 0; x < 60; ++x) before[static_cast<std::size_t>(y * 60 + x)] = occupancy.state({x, y});
    const CellSpan span = look(kFacingWall);
    REQUIRE_FALSE(span.overflow);
    std::vector<bool> listed(60 * 40, false);
    for (std::uint32_t i = 0; i < span.size; ++i)
      listed[static_cast<std::size_t>(span.data[i].y * 60 + span.data[i].x)] = true;
    for (std::int32_t y = 0; y < 40; ++y)
      for (std::int32_t x = 0; x < 60; ++x) {
        const auto i = static_cast<std::size_t>(y * 60 + x);
        CHECK(listed[i] == (before[i] != occupancy.state({x, y})));
      }
  }
  // A list too small keeps what fits and says so.
  room(60, 40);
  wall_at_column(30);
  look(kFacingWall);
  look(kFacingWall);
  CellList<3> small;
  CellSpan span = small.span();
  occupancy.integrate(frame, kFacingWall, cast_sonar(world.view(), frame, kFacingWall, sonar), sonar, span);
  CHECK(span.size == 3);
  CHECK(span.overflow);
}

TEST_CASE("occupancy: bad poses and readings change nothing; sizes are checked") {
  room(20, 20);
  CellSpan span = changes.span();
  const float nan = std::nanf("");
  CHECK(occupancy.integrate(frame, Pose2{Vec2{nan, 1.0F}, 0.0F}, SonarReading{1.0F, true}, sonar, span) == 0);
  CHECK(occupancy.integrate(frame, Pose2{Vec2{1.0F, 1.0F}, 0.0F}, SonarReading{nan, true}, sonar, span) == 0);
  CHECK(occupancy.integrate(frame, Pose2{Vec2{-50.0F, -50.0F}, 0.0F}, SonarReading{1.0F, true}, sonar, span) == 0);
  CHECK(span.size == 0);
  CHECK(count(CellState::unknown) == 400);
  CHECK_FALSE(occupancy.reset(65, 64 * 64 / 65 + 1));
  CHECK_FALSE(occupancy.reset(0, 5));
  CHECK(occupancy.width() == 20);
  CHECK(occupancy.reset(64, 64));
}

TEST_CASE("occupancy: a bumper contact marks a cell for certain; forgetting a disc returns it to unknown") {
  auto g = std::make_unique<OccupancyGrid<40, 40>>();
  REQUIRE(g->reset(40, 40));
  CellList<64> list;
  CellSpan changed = list.span();
  CHECK(g->mark_occupied({10, 10}, changed));
  CHECK(g->state({10, 10}) == CellState::occupied);
  CHECK(g->log_odds({10, 10}) == g->model().clamp_max);
  CHECK(changed.size == 1);
  CHECK_FALSE(g->mark_occupied({40, 3}, changed));  // outside: refused, nothing listed
  CHECK(g->mark_occupied({10, 10}, changed));       // already occupied: no state change
  CHECK(changed.size == 1);

  g->mark_occupied({12, 10}, changed);
  g->mark_occupied({20, 20}, changed);
  changed = list.span();
  // A disc of 0.25 m around (1.05, 1.05), the centre of cell (10, 10): (12, 10) is 0.2 m away.
  CHECK(g->forget_disc(frame, {1.05F, 1.05F}, 0.25F, changed) == 2);
  CHECK(g->state({10, 10}) == CellState::unknown);
  CHECK(g->state({12, 10}) == CellState::unknown);
  CHECK(g->state({20, 20}) == CellState::occupied);  // outside the disc
  CHECK(changed.size == 2);
  CHECK(g->forget_disc(frame, {1.05F, 1.05F}, -1.0F, changed) == 0);  // bad radius: nothing
  CHECK(g->forget_disc(frame, {std::nanf(""), 1.0F}, 1.0F, changed) == 0);
}
