// The paper's sweep protocol: the stop rule, the cost guarantees, and the rows' costs and
// expansions, which are deterministic (only the times are measured, and never asserted here).
#include <catch2/catch.hpp>

#include <memory>

#include "fastnav/offline/figure_map.hpp"
#include "fastnav/offline/sweep.hpp"

using namespace fastnav;
using offline::SweepRow;

namespace {

SweepRow row(double us, std::uint64_t expansions, bool capped = false) {
  SweepRow r;
  r.median_us = us;
  r.expansions = expansions;
  r.capped = capped;
  r.found = !capped;
  return r;
}

// A small figure map, so the textbook A*'s Dijkstra rows take milliseconds.
struct Small {
  offline::FigureMap fm = offline::figure_map([] {
    offline::FigureMapSpec s;
    s.width = 50;
    s.height = 40;
    return s;
  }());
  std::unique_ptr<core::Grid<64, 64>> grid = std::make_unique<core::Grid<64, 64>>();
  std::unique_ptr<core::FastAStar<64, 64>> planner = std::make_unique<core::FastAStar<64, 64>>();
  Small() { REQUIRE(maps::copy_to_grid(fm.map.grid, *grid) == core::GridStatus::ok); }
  offline::SweepQuery query() const { return {grid->view(), fm.start, fm.goal, core::Connectivity::eight}; }
};

offline::SweepSettings quick() {
  offline::SweepSettings s;
  s.repeats = 1;
  s.min_row_s = 0.0;
  return s;
}

}  // namespace

TEST_CASE("sweep: the stop rule -- time decides beyond the tolerance, the work within it") {
  CHECK(offline::keeps_falling(row(100, 50), row(90, 60), 0.03));    // clearly faster
  CHECK_FALSE(offline::keeps_falling(row(100, 50), row(110, 40), 0.03));  // clearly slower
  CHECK(offline::keeps_falling(row(100, 50), row(101, 49), 0.03));   // level, less work
  CHECK_FALSE(offline::keeps_falling(row(100, 50), row(99, 50), 0.03));   // level, same work
  CHECK_FALSE(offline::keeps_falling(row(100, 50), row(98, 51), 0.03));   // level, more work
  CHECK_FALSE(offline::keeps_falling(row(100, 50), row(100, 50), 0.0));   // no tolerance: only equal is level
  CHECK(offline::keeps_falling(row(100, 50), row(99.9, 50), 0.0));
  CHECK_FALSE(offline::keeps_falling(row(100, 50), row(1, 10, true), 0.03));  // a capped row never falls
  CHECK(offline::keeps_falling(row(100, 50, true), row(10, 40), 0.03));       // after one, time decides
}

TEST_CASE("sweep: cost guarantees by formula and weight") {
  const auto at = [](core::Heuristic h, double w, std::uint64_t cost) {
    SweepRow r = row(1, 1);
    r.formula = h;
    r.weight = w;
    r.cost_units = cost;
    return offline::within_guarantee(r, core::Connectivity::eight, 1000);
  };
  CHECK(at(core::Heuristic::octile, 1, 1000));
  CHECK_FALSE(at(core::Heuristic::octile, 1, 1001));
  CHECK_FALSE(at(core::Heuristic::octile, 1, 999));
  CHECK(at(core::Heuristic::manhattan, 0, 1000));
  CHECK_FALSE(at(core::Heuristic::manhattan, 0, 1001));          // w = 0 is Dijkstra, whatever the formula
  CHECK(at(core::Heuristic::manhattan, 1, 5000));                // inadmissible on 8 neighbours
  CHECK_FALSE(at(core::Heuristic::squared_euclidean, 3, 999));   // never below the optimum
  CHECK(at(core::Heuristic::euclidean, 2, 2000));
  CHECK_FALSE(at(core::Heuristic::euclidean, 2, 2001));
  SweepRow capped = row(1, 1, true);
  CHECK(offline::within_guarantee(capped, core::Connectivity::eight, 1000));
}

TEST_CASE("sweep: fixed weights -- deterministic rows, exact at w <= 1 for admissible formulas") {
  Small m;
  offline::SweepSettings s = quick();
  s.fixed_weights = {0, 1, 2};
  const offline::SweepOutcome a = offline::run_sweep(m.query(), s, *m.planner);
  const offline::SweepOutcome b = offline::run_sweep(m.query(), s, *m.planner);
  REQUIRE(a.report);
  REQUIRE(b.report);
  const offline::SweepReport& r = *a.report;
  CHECK(r.guarantee_violations == 0);
  REQUIRE(r.textbook.size() == 15);
  REQUIRE(r.fast.size() == 15);
  CHECK(r.common_rows == 15);
  for (std::size_t i = 0; i < 15; ++i) {
    for (const auto* table : {&r.textbook, &r.fast}) {
      const SweepRow& x = (*table)[i];
      INFO(offline::to_string(x.planner) << " " << core::to_string(x.formula) << " w=" << x.weight);
      CHECK(x.formula == offline::paper_formulas()[i / 3]);
      CHECK(x.weight == static_cast<double>(i % 3));
      REQUIRE(x.found);
      CHECK(x.cost_units >= r.optimal_units);
      if (x.weight == 0 || (x.weight == 1 && core::is_admissible(x.formula, core::Connectivity::eight))) {
        CHECK(x.cost_units == r.optimal_units);
        CHECK(x.suboptimality == 0.0);
      }
      CHECK(x.speedup.has_value());
    }
    // Run twice, the searches are the same; only the clock differs.
    CHECK(a.report->fast[i].expansions == b.report->fast[i].expansions);
    CHECK(a.report->fast[i].cost_units == b.report->fast[i].cost_units);
    CHECK(a.report->textbook[i].expansions == b.report->textbook[i].expansions);
    CHECK(a.report->textbook[i].cost_units == b.report->textbook[i].cost_units);
  }
  // Dijkstra expands the most, whichever formula names the row.
  CHECK(r.fast[0].expansions > r.fast[4].expansions);
  double tb = 0, fast = 0;
  for (std::size_t i = 0; i < 15; ++i) {
    tb += r.textbook[i].median_us;
    fast += r.fast[i].median_us;
  }
  CHECK(r.common_textbook_us == Approx(tb));
  CHECK(r.common_fast_us == Approx(fast));
  CHECK(r.total_speedup == Approx(tb / fast));
}

TEST_CASE("sweep: the protocol -- weights 0, 1, 2, ... and each formula stops as the rule says") {
  Small m;
  offline::SweepSettings s = quick();
  s.max_weight = 6;
  const offline::SweepOutcome out = offline::run_sweep(m.query(), s, *m.planner);
  REQUIRE(out.report);
  for (const auto* table : {&out.report->textbook, &out.report->fast}) {
    std::size_t i = 0;
    for (const core::Heuristic h : offline::paper_formulas()) {
      const std::size_t first = i;
      while (i < table->size() && (*table)[i].formula == h) {
        CHECK((*table)[i].weight == static_cast<double>(i - first));
        if (i > first + 1) CHECK(offline::keeps_falling((*table)[i - 2], (*table)[i - 1], s.level_tolerance));
        ++i;
      }
      REQUIRE(i > first);
      const SweepRow& last = (*table)[i - 1];
      // The last row either stopped the fall or is the highest weight allowed.
      if (i - first >= 2 && last.weight < s.max_weight)
        CHECK_FALSE(offline::keeps_falling((*table)[i - 2], last, s.level_tolerance));
    }
    CHECK(i == table->size());
  }
}

TEST_CASE("sweep: a textbook budget caps its rows, which then stop the sweep") {
  Small m;
  offline::SweepSettings s = quick();
  s.textbook_max_expansions = 10;
  s.formulas = {core::Heuristic::octile, core::Heuristic::chebyshev};
  const offline::SweepOutcome out = offline::run_sweep(m.query(), s, *m.planner);
  REQUIRE(out.report);
  REQUIRE(out.report->textbook.size() == 4);  // w = 0 and w = 1 per formula: a capped row never falls
  for (const SweepRow& r : out.report->textbook) {
    CHECK(r.capped);
    CHECK_FALSE(r.found);
    CHECK(r.expansions == 10);
  }
  CHECK(out.report->fast.size() >= 4);
}

TEST_CASE("sweep: a query without a path, and bad settings, are refused with their reason") {
  Small m;
  offline::SweepQuery q = m.query();
  q.goal = {q.grid.width, 0};
  offline::SweepOutcome out = offline::run_sweep(q, quick(), *m.planner);
  CHECK_FALSE(out.report);
  CHECK(out.status == core::PlanStatus::goal_outside);
  CHECK(out.error == "goal_outside");

  auto walled = std::make_unique<core::Grid<64, 64>>();
  REQUIRE(walled->resize(10, 10) == core::GridStatus::ok);
  for (std::int32_t y = 0; y < 10; ++y) walled->set({5, y}, core::cost::lethal);
  out = offline::run_sweep({walled->view(), {0, 0}, {9, 9}, core::Connectivity::eight}, quick(), *m.planner);
  CHECK(out.status == core::PlanStatus::no_path);
  CHECK(out.error == "no_path");

  offline::SweepSettings s = quick();
  s.formulas.clear();
  CHECK_FALSE(offline::run_sweep(m.query(), s, *m.planner).report);
  s = quick();
  s.weight_step = 0;
  CHECK_FALSE(offline::check(s).empty());
  s = quick();
  s.fixed_weights = {1, 300};
  CHECK_FALSE(offline::check(s).empty());
  s = quick();
  s.run_textbook = s.run_fast = false;
  CHECK_FALSE(offline::check(s).empty());
  CHECK(offline::check(quick()).empty());
}
