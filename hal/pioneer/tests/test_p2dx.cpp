// Unit conversions and the 15-bit position unwrap (p2dx.hpp).
#include <catch2/catch.hpp>

#include <cstdint>

#include "fastnav/pioneer/p2dx.hpp"

using namespace fastnav::pioneer;

TEST_CASE("position_delta unwraps the 15-bit counters", "[pioneer][p2dx]") {
  CHECK(position_delta(100, 130) == 30);
  CHECK(position_delta(130, 100) == -30);
  CHECK(position_delta(0x7FFF, 0x0001) == 2);    // forward across the wrap
  CHECK(position_delta(0x0001, 0x7FFF) == -2);   // backward across the wrap
  CHECK(position_delta(0, 0x3FFF) == 0x3FFF);    // the largest forward step
  CHECK(position_delta(0, 0x4000) == -0x4000);   // ...one more reads as backward
  CHECK(position_delta(0x8005, 0x0006) == 1);    // bit 15 is ignored
  // Summing deltas over a long drive recovers the distance however often it wrapped.
  std::int32_t total = 0;
  std::int32_t truth = 0;
  std::uint16_t prev = wrap_position(0);
  for (int i = 0; i < 1000; ++i) {
    truth += 377;
    const std::uint16_t now = wrap_position(truth);
    total += position_delta(prev, now);
    prev = now;
  }
  CHECK(total == truth);
}

TEST_CASE("wrap_position keeps 0..0x7FFF", "[pioneer][p2dx]") {
  CHECK(wrap_position(0) == 0);
  CHECK(wrap_position(0x8000) == 0);
  CHECK(wrap_position(0x8001) == 1);
  CHECK(wrap_position(-1) == 0x7FFF);
  CHECK(wrap_position(-0x8000) == 0);
}

TEST_CASE("distance, velocity and range units", "[pioneer][p2dx]") {
  CHECK(counts_to_mm(100) == Approx(84.0));
  CHECK(mm_to_counts(84.0) == 100);
  CHECK(mm_to_counts(-84.0) == -100);
  CHECK(mm_to_counts(0.41) == 0);
  CHECK(mm_to_counts(0.43) == 1);  // rounds to nearest
  CHECK(vel_to_mm_s(-250) == Approx(-250.0));
  CHECK(mm_s_to_vel(1e9) == INT16_MAX);  // saturates
  CHECK(mm_s_to_vel(-1e9) == INT16_MIN);
  CHECK(range_to_mm(1000) == Approx(268.0));
  CHECK(mm_to_range(268.0) == 1000);
  CHECK(mm_to_range(-5.0) == 0);
  CHECK(mm_to_range(1e9) == UINT16_MAX);
}

TEST_CASE("heading units: 4096 per turn, normalised to -2048..2047", "[pioneer][p2dx]") {
  constexpr double pi = 3.141592653589793;
  CHECK(heading_to_rad(1024) == Approx(pi / 2));
  CHECK(heading_to_rad(4096) == Approx(2 * pi));
  CHECK(rad_to_heading(pi / 2) == 1024);
  CHECK(rad_to_heading(-pi / 2) == -1024);
  CHECK(rad_to_heading(pi) == -2048);
  CHECK(rad_to_heading(2 * pi + 0.1) == rad_to_heading(0.1));
  CHECK(rad_to_heading(0.0) == 0);
  for (std::int16_t u = -2048; u < 2048; u = static_cast<std::int16_t>(u + 13)) {
    REQUIRE(rad_to_heading(heading_to_rad(u)) == u);
  }
}
