// fastnav replan-bench: replanning while the robot drives, from scratch (the fast A*, the
// baseline) and incrementally (D* Lite), on identical grids, call by call. In each episode the
// robot plans from a start to a goal and walks its path; every few cells the sonars "reveal"
// obstacles near the path ahead and clear some seen earlier, and both planners replan. Costs
// must agree exactly (both are optimal in the same integer units): any difference is reported
// and makes the command fail. Figures only, not a pass/fail test of speed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "commands.hpp"
#include "fastnav/core/dstar_lite.hpp"
#include "fastnav/core/replanner.hpp"
#include "fastnav/maps/movingai.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "stats.hpp"

namespace fastnav::cli {
namespace {

constexpr std::int32_t kSide = nav::kMaxMapSide;  // the navigator's planners, at its capacity
using BenchGrid = core::Grid<kSide, kSide>;
using BenchAStar = core::FastAStar<kSide, kSide>;
using BenchDStar = core::DStarLite<kSide, kSide>;

constexpr std::int32_t kOfficeSide = 1000;
constexpr std::uint32_t kCellsPerReplan = 5;        // the robot replans every this many cells
constexpr std::uint32_t kMaxReplansPerEpisode = 400;

using Rng = std::mt19937_64;
std::int32_t uniform(Rng& rng, std::int32_t lo, std::int32_t hi) {  // inclusive
  return std::uniform_int_distribution<std::int32_t>(lo, hi)(rng);
}

void fill_rect(BenchGrid& g, std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1, core::Cost c) {
  for (std::int32_t y = y0; y <= y1; ++y)
    for (std::int32_t x = x0; x <= x1; ++x) g.set({x, y}, c);
}

// ---------------------------------------------------------------------------------------------
// The default map: an office floor. Corridors 10 cells wide every 100 cells split it into blocks;
// each block is cut into 2 x 2 or 3 x 3 rooms by walls 2 cells thick, with doorways 6 cells wide
// to corridors and to neighbouring rooms, and furniture (random boxes) inside the rooms. Every
// room has a door in its north wall, so each one reaches the corridor above its block.
void make_office(BenchGrid& g, Rng& rng) {
  (void)g.resize(kOfficeSide, kOfficeSide, core::cost::free_space);
  constexpr std::int32_t pitch = 100, corridor = 10, wall = 2, door = 6;
  const auto door_at = [&](std::int32_t from, std::int32_t to) { return uniform(rng, from + wall + 1, to - wall - door - 1); };
  for (std::int32_t by = 0; by < kOfficeSide / pitch; ++by) {
    for (std::int32_t bx = 0; bx < kOfficeSide / pitch; ++bx) {
      const std::int32_t x0 = bx * pitch + corridor, y0 = by * pitch + corridor;
      const std::int32_t x1 = (bx + 1) * pitch - 1, y1 = (by + 1) * pitch - 1;
      fill_rect(g, x0, y1 - wall + 1, x1, y1, core::cost::lethal);  // the block's south and east walls
      fill_rect(g, x1 - wall + 1, y0, x1, y1, core::cost::lethal);
      const std::int32_t n = uniform(rng, 2, 3);
      const std::int32_t room = (x1 - x0 + 1) / n;
      for (std::int32_t ry = 0; ry < n; ++ry) {
        for (std::int32_t rx = 0; rx < n; ++rx) {
          const std::int32_t ax = x0 + rx * room, ay = y0 + ry * room;
          const std::int32_t ex = rx == n - 1 ? x1 : ax + room - 1, ey = ry == n - 1 ? y1 : ay + room - 1;
          fill_rect(g, ax, ay, ex, ay + wall - 1, core::cost::lethal);  // north wall, with a door
          fill_rect(g, ax, ay, ax + wall - 1, ey, core::cost::lethal);  // west wall
          const std::int32_t nx = door_at(ax, ex);
          fill_rect(g, nx, ay, nx + door - 1, ay + wall - 1, core::cost::free_space);
          if (uniform(rng, 0, 4) < 3) {
            const std::int32_t wy = door_at(ay, ey);
            fill_rect(g, ax, wy, ax + wall - 1, wy + door - 1, core::cost::free_space);
          }
          if (ry == n - 1 && uniform(rng, 0, 4) < 3) {  // out to the corridor below
            const std::int32_t sx = door_at(ax, ex);
            fill_rect(g, sx, ey - wall + 1, sx + door - 1, ey, core::cost::free_space);
          }
          if (rx == n - 1 && uniform(rng, 0, 4) < 3) {  // out to the corridor to the east
            const std::int32_t ey2 = door_at(ay, ey);
            fill_rect(g, ex - wall + 1, ey2, ex, ey2 + door - 1, core::cost::free_space);
          }
          const std::int32_t w = ex - ax + 1, h = ey - ay + 1;
          for (std::int32_t k = uniform(rng, 0, 5); k > 0; --k) {  // furniture, clear of the walls
            const std::int32_t fw = uniform(rng, 2, 8), fh = uniform(rng, 2, 6);
            const std::int32_t fx = ax + uniform(rng, wall + 4, std::max(wall + 4, w - wall - 5 - fw));
            const std::int32_t fy = ay + uniform(rng, wall + 4, std::max(wall + 4, h - wall - 5 - fh));
            fill_rect(g, fx, fy, fx + fw - 1, fy + fh - 1, core::cost::lethal);
          }
        }
      }
    }
  }
  for (std::int32_t k = 0; k < 400; ++k) {  // boxes left in the corridors
    const std::int32_t x = uniform(rng, 0, kOfficeSide - 3), y = uniform(rng, 0, kOfficeSide - 3);
    fill_rect(g, x, y, x + uniform(rng, 0, 2), y + uniform(rng, 0, 2), core::cost::lethal);
  }
}

// ---------------------------------------------------------------------------------------------
// The two planners, behind the same interface, and what each call cost.
struct Timed {
  core::PlanResult result;
  double micros = 0;
};

Timed timed_replan(core::Replanner& planner, const core::GridView& grid, core::CellXY start, core::CellXY goal,
                   const core::CellSpan& changed, std::vector<core::CellXY>& cells) {
  core::PathSpan path{cells.data(), static_cast<std::uint32_t>(cells.size()), 0};
  const core::PlanOptions options;  // 8-connected, octile, weight 1: what D* Lite supports
  const auto t0 = std::chrono::steady_clock::now();
  const core::PlanResult r = planner.replan(grid, start, goal, changed, options, path);
  const auto t1 = std::chrono::steady_clock::now();
  return {r, std::chrono::duration<double, std::micro>(t1 - t0).count()};
}

struct Column {
  std::vector<double> micros, expansions;
  void add(const Timed& t) {
    micros.push_back(t.micros);
    expansions.push_back(static_cast<double>(t.result.expansions));
  }
};

struct Bench {
  Bench(BenchGrid& g, core::FromScratchReplanner& a, BenchDStar& d)
      : grid(g), astar(a), dstar(d), astar_cells(g.view().padded_cells()), dstar_cells(g.view().padded_cells()) {}
  BenchGrid& grid;
  core::FromScratchReplanner& astar;
  BenchDStar& dstar;
  std::vector<core::CellXY> astar_cells, dstar_cells;  // path buffers
  std::vector<core::CellXY> changed_cells;
  Column astar_first, dstar_first, astar_replan, dstar_replan;
  std::size_t disagreements = 0, episodes_done = 0, arrivals = 0, dstar_start_overs = 0;

  bool passable(core::CellXY c) const { return grid.contains(c) && core::cost::is_level(grid.at(c)); }

  // Both planners on the grid as it is now; counts a disagreement when their answers differ.
  // Returns D* Lite's path length (0 when there is none).
  std::uint32_t replan_both(core::CellXY start, core::CellXY goal, bool first) {
    core::CellSpan changed{changed_cells.data(), static_cast<std::uint32_t>(changed_cells.size()),
                           static_cast<std::uint32_t>(changed_cells.size()), false};
    if (first) changed.overflow = true;  // a new episode: the last search says nothing
    const Timed a = timed_replan(astar, grid.view(), start, goal, changed, astar_cells);
    const Timed d = timed_replan(dstar, grid.view(), start, goal, changed, dstar_cells);
    changed_cells.clear();
    (first ? astar_first : astar_replan).add(a);
    (first ? dstar_first : dstar_replan).add(d);
    if (!first && dstar.last_stats().started_over) ++dstar_start_overs;
    const bool same = a.result.status == d.result.status &&
                      (a.result.status != core::PlanStatus::found || a.result.cost_units == d.result.cost_units);
    if (!same && ++disagreements <= 10) {
      std::fprintf(stderr, "disagreement at (%d,%d) -> (%d,%d): fast A* %s %u units, D* Lite %s %u units\n", start.x,
                   start.y, goal.x, goal.y, core::to_string(a.result.status), a.result.cost_units,
                   core::to_string(d.result.status), d.result.cost_units);
    }
    return d.result.status == core::PlanStatus::found ? d.result.path_cells : 0;
  }

  void set(core::CellXY c, core::Cost value) {
    if (!grid.contains(c) || grid.at(c) == value) return;
    grid.set(c, value);
    changed_cells.push_back(c);
  }

  // One episode: a start and goal far apart, then walk, reveal, clear and replan until arrival.
  void episode(Rng& rng) {
    const core::GridView v = grid.view();
    core::CellXY start, goal;
    std::uint32_t length = 0;
    const std::int32_t far = std::min(v.width, v.height) / 2;
    for (int plans = 0, draws = 0; plans < 20 && draws < 100000 && length == 0; ++draws) {
      start = {uniform(rng, 0, v.width - 1), uniform(rng, 0, v.height - 1)};
      goal = {uniform(rng, 0, v.width - 1), uniform(rng, 0, v.height - 1)};
      if (!passable(start) || !passable(goal) || std::abs(start.x - goal.x) + std::abs(start.y - goal.y) < far) continue;
      ++plans;
      changed_cells.clear();
      length = replan_both(start, goal, true);
    }
    if (length == 0) return;
    ++episodes_done;
    std::vector<core::CellXY> revealed;  // obstacles the sonars found, oldest first
    for (std::uint32_t replans = 0; replans < kMaxReplansPerEpisode; ++replans) {
      const std::uint32_t ahead = std::min(kCellsPerReplan, length - 1);
      start = dstar_cells[ahead];
      if (start == goal) {
        ++arrivals;
        return;
      }
      // Reveal 1..3 boxes near the path 8..40 cells ahead; clear one seen earlier now and then.
      const std::uint32_t remaining = length - 1 - ahead;
      for (int k = uniform(rng, 1, 3); k > 0 && remaining > 8; --k) {
        const auto at = ahead + static_cast<std::uint32_t>(uniform(rng, 8, static_cast<std::int32_t>(std::min(40U, remaining))));
        const core::CellXY c{dstar_cells[at].x + uniform(rng, -3, 3), dstar_cells[at].y + uniform(rng, -3, 3)};
        const std::int32_t w = uniform(rng, 1, 3), h = uniform(rng, 1, 3);
        for (std::int32_t y = c.y; y < c.y + h; ++y) {
          for (std::int32_t x = c.x; x < c.x + w; ++x) {
            const core::CellXY b{x, y};
            if (b == start || b == goal || !passable(b)) continue;
            set(b, core::cost::lethal);
            revealed.push_back(b);
          }
        }
      }
      if (!revealed.empty() && uniform(rng, 0, 2) == 0) {  // a phantom echo: the oldest few clear again
        const std::size_t n = std::min<std::size_t>(revealed.size(), static_cast<std::size_t>(uniform(rng, 1, 6)));
        for (std::size_t i = 0; i < n; ++i) set(revealed[i], core::cost::free_space);
        revealed.erase(revealed.begin(), revealed.begin() + static_cast<std::ptrdiff_t>(n));
      }
      length = replan_both(start, goal, false);
      if (length == 0 && !revealed.empty()) {  // walled in: wait until the sonars see through the boxes
        for (const core::CellXY c : revealed) set(c, core::cost::free_space);
        revealed.clear();
        length = replan_both(start, goal, false);
      }
      if (length == 0) return;  // no way even so: both planners said so
    }
  }
};

}  // namespace

int replan_bench_command(const ReplanBenchArgs& args) {
  auto grid = std::make_unique<BenchGrid>();
  auto astar_planner = std::make_unique<BenchAStar>();
  auto dstar = std::make_unique<BenchDStar>();
  core::FromScratchReplanner astar(*astar_planner);
  Rng rng(args.seed);
  std::string map_name = "office-" + std::to_string(kOfficeSide) + "x" + std::to_string(kOfficeSide);
  if (args.map.empty()) {
    make_office(*grid, rng);
  } else {
    auto m = maps::load_movingai_map(args.map);
    if (!m) {
      std::fprintf(stderr, "fastnav replan-bench: %s\n", m.error.c_str());
      return 2;
    }
    if (maps::copy_to_grid(*m.value, *grid) != core::GridStatus::ok) {
      std::fprintf(stderr, "fastnav replan-bench: %s: larger than %dx%d or empty\n", args.map.c_str(), kSide, kSide);
      return 2;
    }
    map_name = args.map;
  }
  Bench bench(*grid, astar, *dstar);
  for (std::size_t e = 0; e < args.episodes; ++e) bench.episode(rng);

  const Summary af = summarize(bench.astar_first.micros), df = summarize(bench.dstar_first.micros);
  const Summary ar = summarize(bench.astar_replan.micros), dr = summarize(bench.dstar_replan.micros);
  const Summary ae = summarize(bench.astar_replan.expansions), de = summarize(bench.dstar_replan.expansions);
  const Summary afe = summarize(bench.astar_first.expansions), dfe = summarize(bench.dstar_first.expansions);
  const double time_ratio = ar.median > 0 ? dr.median / ar.median : 0.0;
  const double expansion_ratio = ae.mean > 0 ? de.mean / ae.mean : 0.0;
  const std::size_t replans = bench.astar_replan.micros.size();
  if (args.json) {
    const nlohmann::json j{
        {"map", map_name},
        {"seed", args.seed},
        {"episodes", bench.episodes_done},
        {"arrivals", bench.arrivals},
        {"cells_per_replan", kCellsPerReplan},
        {"replans", replans},
        {"fastastar_median_us", ar.median},
        {"fastastar_p99_us", ar.p99},
        {"fastastar_mean_expansions", ae.mean},
        {"dstar_median_us", dr.median},
        {"dstar_p99_us", dr.p99},
        {"dstar_mean_expansions", de.mean},
        {"ratio_dstar_vs_fastastar", time_ratio},
        {"expansion_ratio_dstar_vs_fastastar", expansion_ratio},
        {"dstar_start_overs", bench.dstar_start_overs},
        {"first_plan_fastastar_median_us", af.median},
        {"first_plan_dstar_median_us", df.median},
        {"first_plan_fastastar_mean_expansions", afe.mean},
        {"first_plan_dstar_mean_expansions", dfe.mean},
        {"fastastar_bytes_per_cell", BenchAStar::storage_bytes / BenchAStar::capacity},
        {"dstar_bytes_per_cell", BenchDStar::storage_bytes / BenchDStar::capacity},
        {"disagreements", bench.disagreements},
    };
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s, seed %llu: %zu episodes (%zu arrived), a replan every %u cells walked\n", map_name.c_str(),
                static_cast<unsigned long long>(args.seed), bench.episodes_done, bench.arrivals, kCellsPerReplan);
    std::printf("  %-24s %8s %11s %11s %14s\n", "planner", "replans", "median_us", "p99_us", "mean_expansions");
    std::printf("  %-24s %8zu %11.1f %11.1f %14.0f\n", "fast A* (from scratch)", replans, ar.median, ar.p99, ae.mean);
    std::printf("  %-24s %8zu %11.1f %11.1f %14.0f\n", "D* Lite (incremental)", bench.dstar_replan.micros.size(),
                dr.median, dr.p99, de.mean);
    std::printf("  D* Lite / fast A*: %.3f median time, %.3f mean expansions (%zu D* Lite start-overs)\n", time_ratio,
                expansion_ratio, bench.dstar_start_overs);
    std::printf("  first plans: fast A* median %.1f us (%.0f expansions), D* Lite median %.1f us (%.0f expansions)\n",
                af.median, afe.mean, df.median, dfe.mean);
    std::printf("  memory: fast A* %zu, D* Lite %zu bytes per cell (grid 1 byte more)\n",
                BenchAStar::storage_bytes / BenchAStar::capacity, BenchDStar::storage_bytes / BenchDStar::capacity);
    std::printf("  cost disagreements: %zu\n", bench.disagreements);
  }
  return bench.disagreements == 0 ? 0 : 1;
}

}  // namespace fastnav::cli
