#include <catch2/catch.hpp>

#include "fastnav/posix/clock.hpp"

using fastnav::hal::kMicrosPerMilli;
using fastnav::hal::kMicrosPerSecond;
using fastnav::hal::Micros;
using fastnav::posix::MonotonicClock;
using fastnav::posix::sleep_us;

TEST_CASE("monotonic clock never steps back", "[posix][clock]") {
  const MonotonicClock clock;
  Micros previous = clock.now_us();
  for (int i = 0; i < 10000; ++i) {
    const Micros now = clock.now_us();
    REQUIRE(now >= previous);
    previous = now;
  }
}

TEST_CASE("sleep_us sleeps at least the time asked for", "[posix][clock]") {
  const MonotonicClock clock;
  const Micros before = clock.now_us();
  sleep_us(20 * kMicrosPerMilli);
  const Micros slept = clock.now_us() - before;
  CHECK(slept >= 20 * kMicrosPerMilli);
  CHECK(slept < 5 * kMicrosPerSecond);
}

TEST_CASE("sleep_us returns at once for zero or negative durations", "[posix][clock]") {
  const MonotonicClock clock;
  const Micros before = clock.now_us();
  sleep_us(0);
  sleep_us(-kMicrosPerSecond);
  CHECK(clock.now_us() - before < kMicrosPerSecond);
}
