#pragma once
// The tool's commands; cli.cpp parses the command line into these arguments.
#include <cstdint>
#include <string>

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

}  // namespace fastnav::cli
