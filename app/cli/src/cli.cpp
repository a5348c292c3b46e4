#include "fastnav/cli/cli.hpp"

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "names.hpp"

namespace fastnav::cli {
namespace {

void add_heuristic_options(CLI::App& cmd, core::Heuristic& heuristic, double& weight) {
  cmd.add_option("--heuristic", heuristic, "octile (default), chebyshev, manhattan, euclidean, squared_euclidean")
      ->transform(CLI::CheckedTransformer(heuristic_names(), CLI::ignore_case));
  cmd.add_option("--weight", weight, "heuristic weight w: 0 Dijkstra, 1 A* (default), >1 weighted A*")
      ->check(CLI::Range(0.0, 255.0));
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"fastnav: fast A* navigation for a Pioneer 2DX-class robot"};
  app.require_subcommand(1);
  int rc = 0;

  ScenArgs scen;
  auto* s = app.add_subcommand("scen", "run every query of a Moving AI scenario and check it against the published optimum");
  s->add_option("map", scen.map, "Moving AI .map file")->required();
  s->add_option("scen", scen.scen, "Moving AI .scen file")->required();
  add_heuristic_options(*s, scen.heuristic, scen.weight);
  s->add_flag("--json", scen.json, "print one JSON object");
  s->callback([&] { rc = scen_command(scen); });

  BenchArgs bench;
  auto* b = app.add_subcommand("bench", "time fastnav, the textbook A* and Boost.Graph A* side by side on the same queries");
  b->add_option("map", bench.map, "Moving AI .map file")->required();
  b->add_option("scen", bench.scen, "Moving AI .scen file")->required();
  add_heuristic_options(*b, bench.heuristic, bench.weight);
  b->add_flag("--json", bench.json, "print one JSON object");
  b->add_option("--textbook-budget", bench.textbook_budget_s, "seconds the textbook A* may use (a random subset of queries)")
      ->check(CLI::NonNegativeNumber);
  b->add_option("--textbook-max", bench.textbook_max, "at most this many textbook queries");
  b->add_flag("--no-boost", bench.no_boost, "skip Boost.Graph");
  b->callback([&] { rc = bench_command(bench); });

  DemoArgs demo;
  demo.data_dir = FASTNAV_DEFAULT_DATA_DIR;
  auto* d = app.add_subcommand("demo", "offline planning demo: every shared Moving AI map, then a side-by-side benchmark");
  d->add_option("--data", demo.data_dir, "folder of .map/.scen pairs")->capture_default_str();
  d->add_option("--textbook-budget", demo.textbook_budget_s, "seconds the textbook A* may use")->check(CLI::NonNegativeNumber);
  d->callback([&] { rc = demo_command(demo); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return rc;
}

}  // namespace fastnav::cli
