#pragma once
// The tool's commands; cli.cpp parses the command line into these arguments.
#include <cstdint>
#include <string>
#include <vector>

#include "fastnav/cli/platform.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::cli {

struct ScenArgs {
  std::string map, scen;
  core::Heuristic heuristic = core::Heuristic::octile;
  double weight = 1.0;
  bool json = false;
};
int scen_command(const ScenArgs& args);

struct BenchArgs {
  std::string map, scen;
  core::Heuristic heuristic = core::Heuristic::octile;
  double weight = 1.0;
  bool json = false;
  double textbook_budget_s = 20.0;  ///< wall time the textbook A* may take in all
  std::size_t textbook_max = 400;   ///< at most this many textbook queries
  bool no_boost = false;
};
int bench_command(const BenchArgs& args);

struct DemoArgs {
  std::string data_dir;
  double textbook_budget_s = 10.0;
};
int demo_command(const DemoArgs& args);

struct OccupancyEvalArgs {
  std::string world = "room";
  std::uint64_t seed = 1;
  bool json = false;
};
int occupancy_eval_command(const OccupancyEvalArgs& args);

struct ProbeArgs {
  std::string robot;     ///< tcp:HOST:PORT or serial:DEVICE[@BAUD]
  double seconds = 3.0;  ///< how long to watch the SIPs before driving
  bool drive = false;
  bool json = false;
};
int probe_command(const ProbeArgs& args, const Platform& platform);

struct SimArgs {
  std::string scenario = "paper-room";  ///< paper-room, random, office-1000, two-room-office
  int obstacles = 2;                     ///< paper-room: 0, 1 (O1) or 2 (O1 and O2)
  std::string mode = "fastnav";          ///< m1, m2, fastnav (the default: every echo, limiters on)
  std::uint64_t seed = 1;                ///< the simulator's sonar noise (and a random scenario)
  std::uint64_t seed_from = 1, seed_to = 1;  ///< --seeds A..B for random scenarios
  bool table = false;
  bool json = false;
  bool trace = false;
  std::string png;
  std::string config;              ///< a JSON object of profile parameters
  std::vector<std::string> set;    ///< KEY=VALUE profile overrides, after the config file
};
int sim_command(const SimArgs& args, const Platform& platform);

struct ReplanBenchArgs {
  std::string map;             ///< a Moving AI .map file; empty: an office floor generated from the seed
  std::size_t episodes = 10;
  std::uint64_t seed = 1;
  bool json = false;
};
int replan_bench_command(const ReplanBenchArgs& args);

struct RunArgs {
  std::string robot;  ///< tcp:HOST:PORT or serial:DEVICE[@BAUD]
  std::string map;    ///< Moving AI .map: the known map
  double resolution_m = 0.1;
  double start_x = 0, start_y = 0, start_heading_deg = 0;
  double goal_x = 0, goal_y = 0;
  std::string mode = "fastnav";
  std::string config;            ///< a JSON object of profile parameters
  std::vector<std::string> set;  ///< KEY=VALUE profile overrides, after the config file
  bool json = false;
  bool trace = false;
};
int run_command(const RunArgs& args, const Platform& platform);

}  // namespace fastnav::cli
