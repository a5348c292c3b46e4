#include "fastnav/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "names.hpp"

namespace fastnav::cli {
namespace {

// A number in [lo, hi]; NaN and text are refused with a message that says what is wanted.
CLI::Validator number_in(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= lo && v <= hi)) return "'" + text + "' is not " + what;
        return {};
      },
      what);
}

void add_heuristic_options(CLI::App& cmd, std::string& heuristic, double& weight) {
  std::vector<std::string> names;
  for (const auto& [name, h] : heuristic_names()) names.push_back(name);
  cmd.add_option("--heuristic", heuristic,
                 "octile (default; also diagonal), chebyshev (max), manhattan (m), euclidean (e), "
                 "squared_euclidean (sqr)")
      ->check(CLI::IsMember(names, CLI::ignore_case))
      ->option_text("NAME");
  cmd.add_option("--weight", weight, "heuristic weight w: 0 Dijkstra, 1 A* (default), >1 weighted A*")
      ->check(number_in(0.0, 255.0, "a weight from 0 to 255"));
}

core::Heuristic heuristic_from(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return heuristic_names().at(lower);
}

}  // namespace

int run(int argc, char** argv, const Platform& platform) {
  CLI::App app{"fastnav: fast A* navigation for a Pioneer 2DX-class robot"};
  app.require_subcommand(1);
  int rc = 0;

  ScenArgs scen;
  std::string scen_heuristic = "octile", bench_heuristic = "octile";
  auto* s = app.add_subcommand("scen", "run every query of a Moving AI scenario and check it against the published optimum");
  s->add_option("map", scen.map, "Moving AI .map file")->required();
  s->add_option("scen", scen.scen, "Moving AI .scen file")->required();
  add_heuristic_options(*s, scen_heuristic, scen.weight);
  s->add_flag("--json", scen.json, "print one JSON object");
  s->callback([&] {
    scen.heuristic = heuristic_from(scen_heuristic);
    rc = scen_command(scen);
  });

  BenchArgs bench;
  auto* b = app.add_subcommand("bench", "time fastnav, the textbook A* and Boost.Graph A* side by side on the same queries");
  b->add_option("map", bench.map, "Moving AI .map file")->required();
  b->add_option("scen", bench.scen, "Moving AI .scen file")->required();
  add_heuristic_options(*b, bench_heuristic, bench.weight);
  b->add_flag("--json", bench.json, "print one JSON object");
  b->add_option("--textbook-budget", bench.textbook_budget_s, "seconds the textbook A* may use (a random subset of queries)")
      ->check(number_in(0.0, 1e6, "a number of seconds from 0 to 1e6"));
  b->add_option("--textbook-max", bench.textbook_max, "at most this many textbook queries")
      ->check(number_in(0.0, 1e9, "a count from 0 to 1e9"));
  b->add_flag("--no-boost", bench.no_boost, "skip Boost.Graph");
  b->callback([&] {
    bench.heuristic = heuristic_from(bench_heuristic);
    rc = bench_command(bench);
  });

  DemoArgs demo;
  demo.data_dir = FASTNAV_DEFAULT_DATA_DIR;
  auto* d = app.add_subcommand("demo", "offline planning demo: every shared Moving AI map, then a side-by-side benchmark");
  d->add_option("--data", demo.data_dir, "folder of .map/.scen pairs")->capture_default_str();
  d->add_option("--textbook-budget", demo.textbook_budget_s, "seconds the textbook A* may use")
      ->check(number_in(0.0, 1e6, "a number of seconds from 0 to 1e6"));
  d->callback([&] { rc = demo_command(demo); });

  OccupancyEvalArgs occ;
  auto* o = app.add_subcommand("occupancy-eval", "drive a scripted route through a built-in world and score the sonar occupancy grid");
  o->add_option("--world", occ.world, "room (the paper's 6 m x 8 m room, default) or office")
      ->check(CLI::IsMember({"room", "office"}));
  o->add_option("--seed", occ.seed, "seed of the sonar noise");
  o->add_flag("--json", occ.json, "print one JSON object");
  o->callback([&] { rc = occupancy_eval_command(occ); });

  ProbeArgs probe;
  auto* pr = app.add_subcommand("probe", "connect to a robot, report its identity, SIP rate and sonars; --drive moves it a little");
  pr->add_option("--robot", probe.robot, "tcp:HOST:PORT (MobileSim, AMRISim, fastnav-robot-sim: port 8101) or serial:DEVICE[@BAUD]")
      ->required()
      ->option_text("ADDRESS");
  pr->add_option("--seconds", probe.seconds, "seconds to watch the SIPs (default 3)")
      ->check(number_in(0.1, 3600.0, "a number of seconds from 0.1 to 3600"));
  pr->add_flag("--drive", probe.drive, "then drive 200 mm/s for 2 s, turn 20 deg/s for 2 s, stop, and report the odometry change");
  pr->add_flag("--json", probe.json, "print one JSON object");
  pr->callback([&] { rc = probe_command(probe, platform); });

  SimArgs sim;
  std::string seeds;
  auto* si = app.add_subcommand("sim", "the navigation controller on the built-in host simulator (the main job)");
  si->add_option("--scenario", sim.scenario, "paper-room (default), random, office-1000, two-room-office")
      ->check(CLI::IsMember({"paper-room", "random", "office-1000", "two-room-office"}));
  si->add_option("--obstacles", sim.obstacles, "paper-room: unknown obstacles, 1 (O1) or 2 (O1 and O2, default), 0")
      ->check(CLI::IsMember({0, 1, 2}));
  si->add_option("--mode", sim.mode, "m1 (paper: 50 mm decision distance, no limiters), m2 (225 mm, limiters), fastnav (default: every echo, limiters)")
      ->check(CLI::IsMember({"m1", "m2", "fastnav"}));
  si->add_flag("--table", sim.table, "run the paper's Table 3: M1 and M2 with one and with two obstacles");
  si->add_option("--seeds", seeds, "random scenarios A..B (e.g. 1..200), with a summary")->option_text("A..B");
  si->add_option("--seed", sim.seed, "seed of the simulator's sonar noise (and of one random scenario)");
  si->add_option("--png", sim.png, "draw the run (for --table: run 4) into this PNG file")->option_text("FILE");
  si->add_option("--config", sim.config, "a JSON object of profile parameters")->option_text("FILE");
  si->add_option("--set", sim.set, "override a profile parameter, KEY=VALUE (repeatable)")->option_text("KEY=VALUE");
  si->add_flag("--json", sim.json, "print JSON: one object per run, then a summary for --seeds");
  si->add_flag("--trace", sim.trace, "print the controller's events to stderr");
  si->callback([&] {
    if (!seeds.empty()) {
      const auto dots = seeds.find("..");
      unsigned long long first = 0, last = 0;
      char tail = 0;
      if (dots == std::string::npos || std::sscanf(seeds.c_str(), "%llu..%llu%c", &first, &last, &tail) != 2 ||
          first > last || last - first > 100000) {
        std::fprintf(stderr, "fastnav sim: --seeds expects A..B with A <= B, got '%s'\n", seeds.c_str());
        rc = 2;
        return;
      }
      sim.seed_from = first;
      sim.seed_to = last;
      if (sim.scenario == "paper-room") sim.scenario = "random";
    } else {
      sim.seed_from = sim.seed_to = sim.seed;
    }
    rc = sim_command(sim, platform);
  });

  ReplanBenchArgs replan;
  auto* rb = app.add_subcommand("replan-bench", "replan while driving: fast A* from scratch vs D* Lite, on identical grids");
  rb->add_option("--map", replan.map, "Moving AI .map file (default: a 1000x1000 office floor made from the seed)")
      ->option_text("FILE");
  rb->add_option("--episodes", replan.episodes, "start-to-goal drives (default 10)")
      ->check(number_in(1.0, 1e6, "a count from 1 to 1e6"));
  rb->add_option("--seed", replan.seed, "seed of the map, the queries and the obstacles");
  rb->add_flag("--json", replan.json, "print one JSON object");
  rb->callback([&] { rc = replan_bench_command(replan); });

  RunArgs run_args;
  std::string start_text, goal_text;
  auto* ru = app.add_subcommand("run", "the navigation controller on a real link: a Pioneer, MobileSim/AMRISim or fastnav-robot-sim");
  ru->add_option("--robot", run_args.robot, "tcp:HOST:PORT or serial:DEVICE[@BAUD]")->required()->option_text("ADDRESS");
  ru->add_option("--map", run_args.map, "the known map, a Moving AI .map file")->required()->option_text("FILE");
  ru->add_option("--resolution", run_args.resolution_m, "metres per map cell (default 0.1)")
      ->check(number_in(0.01, 10.0, "a cell size from 0.01 to 10 m"));
  ru->add_option("--start", start_text, "x,y,heading: metres, metres, degrees")->required()->option_text("X,Y,DEG");
  ru->add_option("--goal", goal_text, "x,y in metres")->required()->option_text("X,Y");
  ru->add_option("--mode", run_args.mode, "m1, m2 or fastnav (default)")->check(CLI::IsMember({"m1", "m2", "fastnav"}));
  ru->add_option("--config", run_args.config, "a JSON object of profile parameters")->option_text("FILE");
  ru->add_option("--set", run_args.set, "override a profile parameter, KEY=VALUE (repeatable)")->option_text("KEY=VALUE");
  ru->add_flag("--json", run_args.json, "print one JSON object");
  ru->add_flag("--trace", run_args.trace, "print the controller's events to stderr");
  ru->callback([&] {
    char tail = 0;
    if (std::sscanf(start_text.c_str(), "%lf,%lf,%lf%c", &run_args.start_x, &run_args.start_y,
                    &run_args.start_heading_deg, &tail) != 3) {
      std::fprintf(stderr, "fastnav run: --start expects x,y,heading, got '%s'\n", start_text.c_str());
      rc = 2;
      return;
    }
    if (std::sscanf(goal_text.c_str(), "%lf,%lf%c", &run_args.goal_x, &run_args.goal_y, &tail) != 2) {
      std::fprintf(stderr, "fastnav run: --goal expects x,y, got '%s'\n", goal_text.c_str());
      rc = 2;
      return;
    }
    rc = run_command(run_args, platform);
  });

  if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* c) { return c->check_name(argv[1]); }).empty()) {
    std::fprintf(stderr, "fastnav: unknown command '%s' (commands: sim, scen, bench, demo, occupancy-eval, probe, replan-bench; see --help)\n", argv[1]);
    return 2;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return rc;
}

}  // namespace fastnav::cli
