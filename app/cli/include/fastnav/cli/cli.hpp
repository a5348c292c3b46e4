#pragma once
// The command-line tools' entry point: a composition root (targets/) makes a Tool with its
// board's Platform, adds the commands it offers, and runs it. Exit codes: 0 success, 1 a check
// failed (mismatch, disagreement, a robot that could not be reached), 2 bad usage or bad input
// (a malformed map, a missing file, a malformed robot address).
#include <memory>
#include <string>

#include "fastnav/cli/platform.hpp"

namespace fastnav::cli {

class Tool {
 public:
  /// `name` is the program as messages name it ("fastnav", "fastnav-arm"); `about` heads --help.
  Tool(std::string name, std::string about, Platform platform);
  ~Tool();
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;

  /// The robot commands, `probe` and `run`, with every option (library fastnav::cli_robot).
  void add_robot_commands();
  /// Every other command: sim, scen, bench, demo, plan, sweep, occupancy-eval, replan-bench,
  /// bridge, telemetry (library fastnav::cli, which needs the host's libraries).
  void add_host_commands();

  /// Parses the command line and runs the command it names; the exit code.
  int run(int argc, char** argv);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fastnav::cli
