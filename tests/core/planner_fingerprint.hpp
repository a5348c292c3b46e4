#pragma once
// A fingerprint of a planner's answers: every status, cost, expansion count and path cell of
// a fixed set of queries (random maps with grey tiles, unknown and lethal cells; every
// heuristic, both connectivities, weights 0 to 3, three unknown_as), hashed (FNV-1a 64).
// tests/core/test_planner_fingerprint.cpp compares it with the figure the fast A* gave before
// its two copies became one search and its per-cell layout changed, so a change in the order
// of expansions (not only in the costs) shows. Header-only, uses the core's public API.
#include <cstdint>

#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/core/random.hpp"

namespace fastnav::core::fingerprint {

struct Hash {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  void add(std::uint32_t v) noexcept {
    for (int i = 0; i < 4; ++i) {
      h ^= (v >> (8 * i)) & 0xFFU;
      h *= 0x100000001B3ULL;
    }
  }
};

struct Tally {
  std::uint64_t hash = 0;
  std::uint32_t queries = 0;
  std::uint32_t found = 0;
  std::uint64_t expansions = 0;
};

/// Plans `maps` x 2 x 5 x 5 queries with `planner` (any capacity >= 42 x 42 padded cells)
/// on `grid` (a Grid<40, 40>) and hashes every answer. O(maps * 50 * 40^2 log).
template <class Planner, class G>
Tally run(Planner& planner, G& grid, int maps, std::uint64_t seed) {
  Random rng{seed};
  Hash hash;
  Tally t;
  static PathBuffer<2048> buffer;
  const float weights[] = {0.0F, 1.0F, 1.0F, 1.5F, 3.0F};
  const Heuristic heuristics[] = {Heuristic::manhattan, Heuristic::chebyshev, Heuristic::octile, Heuristic::euclidean,
                                  Heuristic::squared_euclidean};
  for (int m = 0; m < maps; ++m) {
    const auto w = static_cast<std::int32_t>(8 + rng.next() % 33);
    const auto h = static_cast<std::int32_t>(8 + rng.next() % 33);
    grid.resize(w, h);
    const std::uint32_t wall_pct = rng.next() % 40;
    for (std::int32_t y = 0; y < h; ++y) {
      for (std::int32_t x = 0; x < w; ++x) {
        const std::uint32_t r = rng.next() % 100;
        Cost c = cost::free_space;
        if (r < wall_pct) {
          c = cost::lethal;
        } else if (r < wall_pct + 10) {
          c = static_cast<Cost>(1 + rng.next() % cost::max_level);
        } else if (r < wall_pct + 14) {
          c = cost::unknown;
        }
        grid.set({x, y}, c);
      }
    }
    for (int ci = 0; ci < 2; ++ci) {
      for (const Heuristic he : heuristics) {
        for (const float wt : weights) {
          PlanOptions o;
          o.connectivity = ci == 0 ? Connectivity::eight : Connectivity::four;
          o.heuristic = he;
          o.weight = wt;
          const std::uint32_t u = rng.next() % 3;
          o.unknown_as = u == 0 ? cost::lethal : (u == 1 ? cost::free_space : Cost{60});
          const CellXY s{static_cast<std::int32_t>(rng.next() % static_cast<std::uint32_t>(w)),
                         static_cast<std::int32_t>(rng.next() % static_cast<std::uint32_t>(h))};
          const CellXY g{static_cast<std::int32_t>(rng.next() % static_cast<std::uint32_t>(w)),
                         static_cast<std::int32_t>(rng.next() % static_cast<std::uint32_t>(h))};
          PathSpan path = buffer.span();
          const PlanResult r = planner.plan(grid.view(), s, g, o, path);
          hash.add(static_cast<std::uint32_t>(r.status));
          hash.add(r.cost_units);
          hash.add(r.path_cells);
          hash.add(r.expansions);
          for (std::uint32_t i = 0; i < path.size; ++i) {
            hash.add(static_cast<std::uint32_t>(path.data[i].x));
            hash.add(static_cast<std::uint32_t>(path.data[i].y));
          }
          ++t.queries;
          t.found += r.status == PlanStatus::found;
          t.expansions += r.expansions;
        }
      }
    }
  }
  t.hash = hash.h;
  return t;
}

}  // namespace fastnav::core::fingerprint
