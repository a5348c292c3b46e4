// fastnav demo: the offline planning demo. Every shared Moving AI map is planned query by query
// and checked against its published optimum; then the side-by-side benchmark runs on brc202d.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "workspace.hpp"

namespace fastnav::cli {

int demo_command(const DemoArgs& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> maps;
  for (const auto& entry : fs::directory_iterator(args.data_dir, ec))
    if (entry.path().extension() == ".map" && fs::exists(entry.path().string() + ".scen")) maps.push_back(entry.path());
  if (ec || maps.empty()) {
    std::fprintf(stderr, "fastnav demo: no .map with a .map.scen beside it in %s\n", args.data_dir.c_str());
    return 2;
  }
  std::sort(maps.begin(), maps.end());

  std::printf("fastnav fast A*, octile, w = 1, 8-connected, no corner cutting: every query of every map\n");
  std::printf("%-16s %9s %8s %10s %11s %10s %10s %12s\n", "map", "size", "queries", "mismatches", "max_error",
              "median_us", "p99_us", "mean_expand");
  std::size_t total_mismatches = 0;
  core::PlanOptions options;
  Workspace ws;
  for (const auto& map : maps) {
    if (const std::string err = ws.load(map.string(), map.string() + ".scen"); !err.empty()) {
      std::fprintf(stderr, "fastnav demo: %s\n", err.c_str());
      return 2;
    }
    const ScenReport rep = run_scenario(ws, options);
    total_mismatches += rep.mismatches;
    const std::string size = std::to_string(ws.map.width) + "x" + std::to_string(ws.map.height);
    std::printf("%-16s %9s %8zu %10zu %11.1e %10.1f %10.1f %12.0f\n", map.stem().c_str(), size.c_str(), rep.queries,
                rep.mismatches, rep.max_abs_error, rep.micros.median, rep.micros.p99, rep.expansions.mean);
  }
  std::printf("\n");

  const fs::path brc = fs::path(args.data_dir) / "brc202d.map";
  int rc = total_mismatches == 0 ? 0 : 1;
  if (fs::exists(brc)) {
    BenchArgs bench;
    bench.map = brc.string();
    bench.scen = brc.string() + ".scen";
    bench.textbook_budget_s = args.textbook_budget_s;
    rc = std::max(rc, bench_command(bench));
  }
  return rc;
}

}  // namespace fastnav::cli
