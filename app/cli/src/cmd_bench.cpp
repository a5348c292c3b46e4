// fastnav bench: fastnav's fast A*, its jump-point search, the paper's textbook A* and
// Boost.Graph's astar_search on the same queries in the same run. The peers run interleaved with fastnav, query by query, so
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
constexpr double kJpsBytesPerCell =
    sizeof(core::Cost) + static_cast<double>(WorkJumpPoints::storage_bytes) / WorkJumpPoints::capacity;

}  // namespace

int bench_command(const BenchArgs& args) {
  Workspace ws;
  if (const std::string err = ws.load(args.map, args.scen); !err.empty()) {
    std::fprintf(stderr, "fastnav bench: %s\n", err.c_str());
    return 2;
  }
  if (!args.band.empty()) ws.apply_band(args.band);
  core::PlanOptions options;
  options.heuristic = args.heuristic;
  options.weight = static_cast<float>(args.weight);
  const bool exact = guarantee_for(options) == Guarantee::exact;
  const bool with_jps = core::JumpPointBase::supports(options);
  if (args.planner == PlannerKind::jps && !with_jps) {
    std::fprintf(stderr, "fastnav bench: the jump-point search answers 8-connected queries at weight 0 or 1 with an "
                         "octile, Chebyshev or Euclidean heuristic only\n");
    return 2;
  }
  const PlannerKind kind = args.planner;
  const auto& queries = ws.scenario.queries;
  const core::GridView view = ws.grid->view();

  std::optional<peers::BoostAStar> boost;
  double boost_build_ms = 0;
  if (!args.no_boost) boost_build_ms = time_us([&] { boost.emplace(view); }) / 1000.0;
  peers::TextbookAStar textbook(view);

  for (std::size_t i = 0; i < std::min<std::size_t>(queries.size(), 200); ++i) {  // warm-up
    ws.plan(queries[i], options);
    if (with_jps) ws.plan(queries[i], options, PlannerKind::jps);
  }

  core::PlanOptions bucket_options = options;
  bucket_options.bucket_queue = true;
  if (args.bucket_queue)
    for (std::size_t i = 0; i < std::min<std::size_t>(queries.size(), 200); ++i) ws.plan(queries[i], bucket_options);
  Column fast, jps, bst, tb, fast_on_tb, bucket;
  std::size_t bucket_other_expansions = 0;
  std::size_t disagreements = 0;
  auto disagree = [&](std::size_t i, const char* peer, std::uint64_t peer_units, std::uint32_t fast_units) {
    if (!exact || peer_units == fast_units) return;
    if (++disagreements <= 10)
      std::fprintf(stderr, "disagreement on query %zu: fastnav %u units, %s %llu units\n", i + 1, fast_units, peer,
                   static_cast<unsigned long long>(peer_units));
  };
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto& q = queries[i];
    const auto ta = ws.plan(q, options);
    fast.micros.push_back(ta.micros);
    fast.expansions.push_back(ta.result.expansions);
    if (args.bucket_queue) {
      const auto tq = ws.plan(q, bucket_options);
      bucket.micros.push_back(tq.micros);
      bucket.expansions.push_back(tq.result.expansions);
      if (tq.result.expansions != ta.result.expansions) ++bucket_other_expansions;
      if ((tq.result.status != ta.result.status || tq.result.cost_units != ta.result.cost_units) && ++disagreements <= 10)
        std::fprintf(stderr, "disagreement on query %zu: heap %s %u units, buckets %s %u units\n", i + 1,
                     core::to_string(ta.result.status), ta.result.cost_units, core::to_string(tq.result.status),
                     tq.result.cost_units);
    }
    const auto t = with_jps ? ws.plan(q, options, PlannerKind::jps) : ta;
    if (with_jps) {
      jps.micros.push_back(t.micros);
      jps.expansions.push_back(t.result.expansions);
      if (t.result.status != ta.result.status && ++disagreements <= 10)
        std::fprintf(stderr, "disagreement on query %zu: fast A* %s, jps %s\n", i + 1, core::to_string(ta.result.status),
                     core::to_string(t.result.status));
      disagree(i, "jps", t.result.cost_units, ta.result.cost_units);
    }
    if (boost) {
      peers::PeerResult r;
      bst.micros.push_back(time_us([&] { r = boost->plan(q.start, q.goal, args.heuristic, args.weight); }));
      bst.expansions.push_back(static_cast<double>(r.expansions));
      disagree(i, "boost", r.cost_units, t.result.cost_units);
    }
  }

  // The jump points again alone, query after query as warthog's runner times its searches:
  // interleaved with the A* runs above, whose per-cell arrays (MiBs on a 512 x 512 map) evict
  // the jump points' bit views from the caches between its queries.
  Column jps_alone;
  if (with_jps)
    for (const auto& q : queries) jps_alone.micros.push_back(ws.plan(q, options, PlannerKind::jps).micros);

  // The textbook A* is quadratic: a random subset, as many queries as the time budget allows.
  std::vector<std::size_t> order(queries.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937{2012});
  double spent_us = 0;
  for (std::size_t i : order) {
    if (tb.micros.size() >= args.textbook_max || spent_us >= args.textbook_budget_s * 1e6) break;
    const auto& q = queries[i];
    const auto t = ws.plan(q, options, kind);
    peers::PeerResult r;
    const double us = time_us([&] { r = textbook.plan(q.start, q.goal, options); });
    spent_us += us;
    tb.micros.push_back(us);
    tb.expansions.push_back(static_cast<double>(r.expansions));
    fast_on_tb.micros.push_back(t.micros);
    disagree(i, "textbook", r.cost_units, t.result.cost_units);
  }

  const Summary a = summarize(fast.micros), ae = summarize(fast.expansions);
  // The bucket queue beside the heap: ns per expansion as total time over total expansions.
  const Summary q = summarize(bucket.micros), qe = summarize(bucket.expansions);
  double heap_ns = 0, bucket_ns = 0, heap_exp = 0, bucket_exp = 0;
  for (std::size_t i = 0; args.bucket_queue && i < fast.micros.size(); ++i) {
    heap_ns += fast.micros[i] * 1000.0;
    heap_exp += fast.expansions[i];
    bucket_ns += bucket.micros[i] * 1000.0;
    bucket_exp += bucket.expansions[i];
  }
  const Summary jp = summarize(jps.micros), je = summarize(jps.expansions), jpa = summarize(jps_alone.micros);
  // The peers are compared with the planner --planner names.
  const Summary f = kind == PlannerKind::jps ? jp : a;
  const double r_jps = with_jps ? ratio(jp.median, a.median) : 0.0;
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
        {"planner", to_string(kind)},
        {"band", args.band},
        {"fastnav_median_us", a.median},
        {"fastnav_mean_us", a.mean},
        {"fastnav_p99_us", a.p99},
        {"fastnav_mean_expansions", ae.mean},
        {"jps_median_us", with_jps ? nlohmann::json(jp.median) : nlohmann::json(nullptr)},
        {"jps_mean_us", with_jps ? nlohmann::json(jp.mean) : nlohmann::json(nullptr)},
        {"jps_p99_us", with_jps ? nlohmann::json(jp.p99) : nlohmann::json(nullptr)},
        {"jps_alone_median_us", with_jps ? nlohmann::json(jpa.median) : nlohmann::json(nullptr)},
        {"jps_alone_p99_us", with_jps ? nlohmann::json(jpa.p99) : nlohmann::json(nullptr)},
        {"jps_mean_expansions", with_jps ? nlohmann::json(je.mean) : nlohmann::json(nullptr)},
        {"jps_median_expansions", with_jps ? nlohmann::json(je.median) : nlohmann::json(nullptr)},
        {"ratio_jps_vs_astar", with_jps ? nlohmann::json(r_jps) : nlohmann::json(nullptr)},
        {"speedup_jps_vs_astar", with_jps ? nlohmann::json(ratio(a.median, jp.median)) : nlohmann::json(nullptr)},
        {"jps_bytes_per_cell", kJpsBytesPerCell},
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
    if (args.bucket_queue) {
      j["bucket_median_us"] = q.median;
      j["bucket_mean_us"] = q.mean;
      j["bucket_mean_expansions"] = qe.mean;
      j["ratio_bucket_vs_heap"] = ratio(q.median, a.median);
      j["heap_ns_per_expansion"] = ratio(heap_ns, heap_exp);
      j["bucket_ns_per_expansion"] = ratio(bucket_ns, bucket_exp);
      j["bucket_other_expansions"] = bucket_other_expansions;
    }
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %zu queries, heuristic %s, weight %g; time per query, side by side in one run\n",
                args.map.c_str(), queries.size(), core::to_string(args.heuristic), args.weight);
    std::printf("  %-22s %8s %11s %11s %11s %12s  %s\n", "planner", "queries", "median_us", "mean_us", "p99_us",
                "mean_expand", "fastnav/peer (median)");
    if (!args.band.empty()) {
      std::printf("  weighted: cost levels");
      for (const int l : args.band) std::printf(" %d", l);
      std::printf(" at Chebyshev distance 1..%zu from obstacles\n", args.band.size());
    }
    std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f\n", "fastnav fast A*", fast.micros.size(), a.median, a.mean,
                a.p99, ae.mean);
    if (with_jps)
      std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f  jps/astar %.3f (%.1fx faster)\n", "fastnav jump points",
                  jps.micros.size(), jp.median, jp.mean, jp.p99, je.mean, r_jps, ratio(a.median, jp.median));
    if (with_jps)
      std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12s  the same, query after query alone (warm caches)\n",
                  "jump points alone", jps_alone.micros.size(), jpa.median, jpa.mean, jpa.p99, "");
    if (args.bucket_queue) {
      std::printf("  %-22s %8zu %11.1f %11.1f %11.1f %12.0f  buckets/heap %.3f (median); ns per expansion: heap %.1f, "
                  "buckets %.1f; %zu queries expanded otherwise\n",
                  "fastnav A* buckets", bucket.micros.size(), q.median, q.mean, q.p99, qe.mean, ratio(q.median, a.median),
                  heap_ns / heap_exp, bucket_ns / bucket_exp, bucket_other_expansions);
    }
    std::printf("  peers against: fastnav %s\n", to_string(kind));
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
