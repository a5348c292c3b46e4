// The fast A*'s answers, query by query, as they were before its two copies (planner.cpp and
// compact_planner.cpp) became one search and its per-cell layout changed: the fingerprints
// below are what main's FastAStar and CompactFastAStar (commit 787f518) gave for these exact
// queries. A change in any status, cost, path cell or expansion count -- so also in the order
// of expansions, which costs alone would not show -- changes them.
#include <catch2/catch.hpp>
#include <string>
#include <type_traits>

#include "fastnav/core/compact_planner.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/replanner.hpp"
#include "planner_fingerprint.hpp"

using namespace fastnav::core;

namespace {
Grid<40, 40> grid;
FastAStar<40, 40> full;
FastAStar<40, 40, 48> small;
CompactFastAStar<40, 40> compact_full;
CompactFastAStar<40, 40, 48> compact_small;

constexpr std::uint64_t kFullHash = 0x2745d313cef7fec4ULL;   // 10,000 queries, 6,027 found, 634,377 expansions
constexpr std::uint64_t kSmallHash = 0x5e1a093410b5fa5aULL;  // 48 open slots: 4,912 found, 444,285 expansions
}  // namespace

TEST_CASE("fingerprint: FastAStar answers as before the one search, every setting", "[fingerprint]") {
  const auto a = fingerprint::run(full, grid, 200, 0x5EED0001ULL);
  CHECK(a.queries == 10000);
  CHECK(a.found == 6027);
  CHECK(a.expansions == 634377);
  CHECK(a.hash == kFullHash);
}

TEST_CASE("fingerprint: a small open list fills where it filled before", "[fingerprint]") {
  const auto b = fingerprint::run(small, grid, 200, 0x5EED0002ULL);
  CHECK(b.found == 4912);
  CHECK(b.expansions == 444285);
  CHECK(b.hash == kSmallHash);
}

TEST_CASE("fingerprint: CompactFastAStar answers as FastAStar did, full and small open lists", "[fingerprint][compact]") {
  CHECK(fingerprint::run(compact_full, grid, 200, 0x5EED0001ULL).hash == kFullHash);
  CHECK(fingerprint::run(compact_small, grid, 200, 0x5EED0002ULL).hash == kSmallHash);
}

TEST_CASE("fingerprint: both planners serve behind Planner and FromScratchReplanner", "[fingerprint][compact]") {
  Planner& wide = full;
  Planner& narrow = compact_full;
  CHECK(fingerprint::run(wide, grid, 40, 0x5EED0003ULL).hash == fingerprint::run(narrow, grid, 40, 0x5EED0003ULL).hash);
  CHECK(narrow.capacity_cells() == 42U * 42U);
  CHECK(narrow.open_capacity() == 42U * 42U);

  REQUIRE(grid.resize(20, 10) == GridStatus::ok);
  FromScratchReplanner a(full), b(compact_full);
  Replanner& ra = a;
  Replanner& rb = b;
  PathBuffer<64> pa, pb;
  PathSpan sa = pa.span(), sb = pb.span();
  CellSpan none{};
  const PlanResult x = ra.replan(grid.view(), {0, 0}, {19, 9}, none, PlanOptions{}, sa);
  const PlanResult y = rb.replan(grid.view(), {0, 0}, {19, 9}, none, PlanOptions{}, sb);
  REQUIRE(x.status == PlanStatus::found);
  CHECK(y.status == x.status);
  CHECK(y.cost_units == x.cost_units);
  CHECK(y.expansions == x.expansions);
  REQUIRE(sb.size == sa.size);
  for (std::uint32_t i = 0; i < sa.size; ++i) CHECK(*sb.at(i) == *sa.at(i));
  CHECK(std::string(rb.name()) == "fast-astar");
}

TEST_CASE("span: bounded access, push past the capacity sets overflow", "[span]") {
  CellList<3> storage;
  CellSpan s = storage.span();
  CHECK(s.empty());
  CHECK(s.at(0) == nullptr);
  CHECK(s.push({1, 2}));
  CHECK(s.push({3, 4}));
  CHECK(s.push({5, 6}));
  CHECK(s.full());
  CHECK_FALSE(s.overflow);
  CHECK_FALSE(s.push({7, 8}));
  CHECK(s.overflow);
  CHECK(s.size == 3);
  REQUIRE(s.at(2) != nullptr);
  CHECK(*s.at(2) == CellXY{5, 6});
  CHECK(s.at(3) == nullptr);
  CHECK(s.at(0xFFFFFFFFU) == nullptr);
  int n = 0;
  for (const CellXY c : s) n += c.x;
  CHECK(n == 9);
  s.clear();
  CHECK(s.size == 0);
  CHECK_FALSE(s.overflow);
  CHECK(s.at(0) == nullptr);
  // A path buffer hands out the same type.
  PathBuffer<2> path;
  PathSpan p = path.span();
  static_assert(std::is_same_v<PathSpan, CellSpan>);
  CHECK(p.capacity == 2);
  CHECK(p.push({0, 0}));
}
