// fastnav bench: fastnav's fast A*, the paper's textbook A* and Boost.Graph's astar_search on
// the same queries in the same run. The peers run interleaved with fastnav, query by query, so
// that a noisy machine slows all of them alike.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>

#include "commands.hpp"
#include "fastnav/peers/boost_astar.hpp"
#include "fastnav/peers/textbook_astar.hpp"
#include "stats.hpp"
#include "workspace.hpp"

namespace fastnav::cli {
namespace {

template <class F>
double time_us(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

struct Column {
  std::vector<double> micros, expansions;
};

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

// The grid's byte and the planner's share of each cell (its open list holds every cell here).
constexpr std::size_t kBytesPerCell = sizeof(core::Cost) + WorkPlanner::storage_bytes / WorkPlanner::capacity;

}  // namespace

int bench_command(const BenchArgs& args) {
  Workspace ws;
  if (const std::string err = ws.load(args.map, args.scen); !err.empty()) {
    std::fprintf(stderr, "fastnav bench: %s\n", err.c_str());
    return 2;
  }
  core::PlanOptions options;
  options.heuristic = args.heuristic;
  options.weight = static_cast<float>(args.weight);
  const bool exact = guarantee_for(options) == Guarantee::exact;
  const auto& queries = ws.scenario.queries;
  const core::GridView view = ws.grid->view();

  std::optional<peers::BoostAStar> boost;
  double boost_build_ms = 0;
  if (!args.no_boost) boost_build_ms = time_us([&] { boost.emplace(view); }) / 1000.0;
  peers::TextbookAStar textbook(view);

  for (std::size_t i = 0; i < std::min<std::size_t>(queries.size(), 200); ++i) ws.plan(queries[i], options);  // warm-up

  Column fast, bst, tb, fast_on_tb;
  std::size_t disagreements = 0;
  auto disagree = [&](std::size_t i, const char* peer, std::uint64_t peer_units, std::uint32_t fast_units) {
    if (!exact || peer_units == fast_units) return;
    if (++disagreements <= 10)
      std::fprintf(stderr, "disagreement on query %zu: fastnav %u units, %s %llu units\n", i + 1, fast_units, peer,
                   static_cast<unsigned long long>(peer_units));
  };
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto& q = queries[i];
    const auto t = ws.plan(q, options);
    fast.micros.push_back(t.micros);
    fast.expansions.push_back(t.result.expansions);
    if (boost) {
      peers::PeerResult r;
      bst.micros.push_back(time_us([&] { r = boost->plan(q.start, q.goal, args.heuristic, args.weight); }));
      bst.expansions.push_back(static_cast<double>(r.expansions));
      disagree(i, "boost", r.cost_units, t.result.cost_units);
    }
  }

  // The textbook A* is quadratic: a random subset, as many queries as the time budget allows.
  std::vector<std::size_t> order(queries.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937{2012});
  double spent_us = 0;
  for (std::size_t i : order) {
    if (tb.micros.size() >= args.textbook_max || spent_us >= args.textbook_budget_s * 1e6) break;
    const auto& q = queries[i];
    const auto t = ws.plan(q, options);
    peers::PeerResult r;
    const double us = time_us([&] { r = textbook.plan(q.start, q.goal, options); });
    spent_us += us;
    tb.micros.push_back(us);
    tb.expansions.push_back(static_cast<double>(r.expansions));
    fast_on_tb.micros.push_back(t.micros);
    disagree(i, "textbook", r.cost_units, t.result.cost_units);
  }

  const Summary f = summarize(fast.micros), fe = summarize(fast.expansions);
  const Summary b = summarize(bst.micros), be = summarize(bst.expansions);
  const Summary t = summarize(tb.micros), te = summarize(tb.expansions), ft = summarize(fast_on_tb.micros);
  const double r_boost = ratio(f.median, b.median);
  const double r_textbook = ratio(ft.median, t.median);
  if (args.json) {
    nlohmann::json j{
        {"map", args.map},
        {"queries", queries.size()},
        {"heuristic", core::to_string(args.heuristic)},
        {"weight", args.weight},
        {"fastnav_median_us", f.median},
        {"fastnav_mean_us", f.mean},
        {"fastnav_p99_us", f.p99},
        {"fastnav_mean_expansions", fe.mean},
        {"boost_median_us", boost ? nlohmann::json(b.median) : nlohmann::json(nullptr)},
        {"boost_mean_us", boost ? nlohmann::json(b.mean) : nlohmann::json(nullptr)},
        {"boost_mean_expansions", boost ? nlohmann::json(be.mean) : nlohmann::json(nullptr)},
        {"boost_build_ms", boost_build_ms},
        {"textbook_queries", tb.micros.size()},
        {"textbook_median_us", t.median},
        {"textbook_mean_us", t.mean},
        {"textbook_mean_expansions", te.mean},
        {"textbook_subset_fastnav_median_us", ft.median},
        {"ratio_vs_boost", boost ? nlohmann::json(r_boost) : nlohmann::json(nullptr)},
        {"ratio_vs_textbook", r_textbook},
        {"speedup_vs_boost", boost ? nlohmann::json(ratio(b.median, f.median)) : nlohmann::json(nullptr)},
        {"speedup_vs_textbook", ratio(t.median, ft.median)},
        {"disagreements", disagreements},
        {"fastnav_bytes_per_cell", kBytesPerCell},
    };
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %zu queries, heuristic %s, weight %g; time per query, side by side in one run\n",
                args.map.c_str(), queries.size(), core::to_string(args.heuristic), args.weight);
    std::printf("  %-22s %8s %11s %11s %11s %12s  %s\n", "planner", "queries", "median_us", "mean_us", "p99_us",
                "mean_expand", "fastnav/peer (median)");
    std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f\n", "fastnav fast A*", fast.micros.size(), f.median, f.mean,
                f.p99, fe.mean);
    if (boost)
      std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f  %.3f (%.1fx faster)\n", "Boost.Graph astar_search",
                  bst.micros.size(), b.median, b.mean, b.p99, be.mean, r_boost, ratio(b.median, f.median));
    std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f  %.5f (%.0fx faster; fastnav median %.1f us on this subset)\n",
                "textbook A* (paper)", tb.micros.size(), t.median, t.mean, t.p99, te.mean, r_textbook,
                ratio(t.median, ft.median), ft.median);
    if (boost) std::printf("  Boost graph built once in %.1f ms (not in the per-query times)\n", boost_build_ms);
    std::printf("  cost disagreements between planners: %zu\n", disagreements);
    std::printf("  fastnav memory: %zu bytes per cell (grid 1 + planner %zu)\n", kBytesPerCell, kBytesPerCell - 1);
  }
  return disagreements == 0 ? 0 : 1;
}

}  // namespace fastnav::cli
