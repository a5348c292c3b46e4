// The board's cycle-time histogram: exact below 16 us, bins 12.5 % wide above, quantiles as
// upper bounds that never pass the maximum, the top bin catching what is larger.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "fastnav/firmware/cycle_times.hpp"

using fastnav::firmware::CycleTimes;

TEST_CASE("firmware: every time falls in a bin whose upper edge holds it, and the bins cover 0 .. 2^24 - 1 in order") {
  std::uint32_t previous_bin = 0;
  for (std::uint32_t v = 0; v < CycleTimes::kMaxUs; v = v < 4096 ? v + 1 : v + v / 64) {
    const std::uint32_t b = CycleTimes::bin_of(v);
    REQUIRE(b < CycleTimes::kBins);
    REQUIRE(b >= previous_bin);
    REQUIRE(v <= CycleTimes::upper_of(b));
    if (b > 0) REQUIRE(v > CycleTimes::upper_of(b - 1));  // and not in the bin below
    REQUIRE(CycleTimes::upper_of(b) <= v + v / 8 + 1);     // at most 12.5 % above
    previous_bin = b;
  }
  CHECK(CycleTimes::bin_of(CycleTimes::kMaxUs) == CycleTimes::kBins - 1);
  CHECK(CycleTimes::upper_of(CycleTimes::kBins - 1) == CycleTimes::kMaxUs);
}

TEST_CASE("firmware: the p50 and p99 of recorded cycle times are upper bounds within 12.5 %, the maximum exact") {
  CycleTimes t;
  CHECK(t.quantile_upper_us(0.99) == 0);
  std::vector<std::uint32_t> times;
  for (std::uint32_t i = 0; i < 1000; ++i) times.push_back(200 + (i * 7919U) % 1800);  // 200 .. 1999 us
  times.push_back(45000);                                                              // one long plan
  for (const std::uint32_t v : times) t.add(v);
  std::sort(times.begin(), times.end());
  const auto exact = [&](double q) { return times[static_cast<std::size_t>(q * static_cast<double>(times.size())) - 1]; };
  CHECK(t.count() == 1001);
  CHECK(t.max_us() == 45000);
  for (const double q : {0.5, 0.99}) {
    CHECK(t.quantile_upper_us(q) >= exact(q));
    CHECK(t.quantile_upper_us(q) <= exact(q) + exact(q) / 8 + 1);
  }
  CHECK(t.quantile_upper_us(1.0) == 45000);
  t.add(-5);
  t.add(1'000'000'000);  // past the top: counted there, the maximum saturates
  CHECK(t.max_us() == CycleTimes::kMaxUs);
}
