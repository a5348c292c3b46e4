// Composition root for the robot's onboard computer (Arm Linux): fastnav-arm, the
// navigation controller. `run` and `probe` are the host tool's commands (app/cli, the same
// sources and options); this file is the one place that knows the robot is a Pioneer behind
// a serial port or TCP (hal/pioneer over hal/posix).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <variant>

#include "commands.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "pioneer_robot.hpp"
#include "robot_options.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/robot_address.hpp"

namespace {

using namespace fastnav;

constexpr hal::Micros kTcpConnectTimeout = 3 * hal::kMicrosPerSecond;

cli::OpenedRobot open_pioneer(const std::string& text, const cli::RobotChoice& choice, const hal::Clock& clock) {
  cli::OpenedRobot out;
  auto address = posix::parse_robot_address(text);
  if (!address) {
    out.error = address.error();
    out.bad_address = true;
    return out;
  }
  const posix::RobotAddress where = address.value();
  pioneer::LinkOpener opener = [where]() -> pioneer::OpenedLink {
    auto link = posix::open_robot_link(where, kTcpConnectTimeout);
    if (!link) return {nullptr, link.error()};
    return {std::move(link).value(), {}};
  };
  std::optional<pioneer::BaseConfig> config = linux_board::base_config(choice, out);
  if (!config) return out;
  // ARIA's radio-modem string, for the serial-to-radio bridges some Pioneers carry.
  config->session.send_modem_preamble = std::holds_alternative<posix::SerialAddress>(where);
  auto base = std::make_unique<pioneer::PioneerBase>(std::move(opener), clock, std::move(*config));
  pioneer::PioneerBase* raw = base.get();
  out.diagnostics = [raw] {
    const pioneer::BaseHealth h = raw->health();
    std::string d = "faults " + std::to_string(h.faults) + ", reconnects " + std::to_string(h.reconnects) +
                    ", bad checksums " + std::to_string(h.reader.bad_checksums) + ", junk bytes " +
                    std::to_string(h.reader.junk_bytes) + ", pulses " + std::to_string(h.session.pulses_sent) +
                    ", watchdog stops " + std::to_string(h.session.watchdog_stops);
    if (!h.last_error.empty()) d += ", last error: " + h.last_error;
    return d;
  };
  linux_board::attach(out, std::move(base), choice);
  return out;
}

// The host tool's number check (app/cli/src/cli.cpp), for the same messages.
CLI::Validator number_in(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= lo && v <= hi)) return "'" + text + "' is not " + what;
        return {};
      },
      what);
}

}  // namespace

int main(int argc, char** argv) {
  static const posix::MonotonicClock clock;
  cli::Platform platform;
  platform.clock = &clock;
  platform.open_robot = [](const std::string& address, const cli::RobotChoice& choice) {
    return open_pioneer(address, choice, clock);
  };
  platform.sleep = [](hal::Micros us) { posix::sleep_us(us); };
  // No simulator, bridge or telemetry reader on the onboard computer: the commands that
  // need them are the host tool's.

  CLI::App app{"fastnav-arm: the fastnav navigation controller for a Pioneer 2DX's onboard computer"};
  app.require_subcommand(1);
  int rc = 0;

  cli::ProbeArgs probe;
  auto* pr = app.add_subcommand("probe", "connect to a robot, report its identity, SIP rate and sonars; --drive moves it a little");
  pr->add_option("--robot", probe.robot, "tcp:HOST:PORT (MobileSim, AMRISim, fastnav-robot-sim: port 8101) or serial:DEVICE[@BAUD]")
      ->required()
      ->option_text("ADDRESS");
  cli::add_robot_link_options(*pr, probe.robot_choice);
  pr->add_option("--seconds", probe.seconds, "seconds to watch the SIPs (default 3)")
      ->check(number_in(0.1, 3600.0, "a number of seconds from 0.1 to 3600"));
  pr->add_flag("--drive", probe.drive, "then drive 200 mm/s for 2 s, turn 20 deg/s for 2 s, stop, and report the odometry change");
  pr->add_flag("--json", probe.json, "print one JSON object");
  pr->callback([&] { rc = cli::probe_command(probe, platform); });

  cli::RunArgs run_args;
  std::string start_text, goal_text;
  auto* ru = app.add_subcommand("run", "the navigation controller on a real link: a Pioneer, MobileSim/AMRISim or fastnav-robot-sim");
  ru->add_option("--robot", run_args.robot, "tcp:HOST:PORT or serial:DEVICE[@BAUD]")->required()->option_text("ADDRESS");
  cli::add_robot_link_options(*ru, run_args.robot_choice);
  ru->add_option("--map", run_args.map, "the known map: a Moving AI .map or an ARIA/MobileSim .map file")
      ->required()
      ->option_text("FILE");
  ru->add_option("--resolution", run_args.resolution_m, cli::kRunResolutionHelp)
      ->check(number_in(0.01, 10.0, "a cell size from 0.01 to 10 m"));
  ru->add_option("--start", start_text, cli::kRunStartHelp)->required()->option_text("X,Y,DEG|dock|home");
  ru->add_option("--goal", goal_text, cli::kRunGoalHelp)->required()->option_text("X,Y|NAME");
  ru->add_option("--mode", run_args.mode, "m1, m2 or fastnav (default)")->check(CLI::IsMember({"m1", "m2", "fastnav"}));
  ru->add_option("--config", run_args.config, "a JSON object of profile parameters")->option_text("FILE");
  ru->add_option("--set", run_args.set, "override a profile parameter, KEY=VALUE (repeatable)")->option_text("KEY=VALUE");
  ru->add_flag("--json", run_args.json, "print one JSON object");
  ru->add_flag("--trace", run_args.trace, "print the controller's events to stderr");
  ru->callback([&] {
    if (const std::string error = cli::parse_run_places(start_text, goal_text, run_args); !error.empty()) {
      std::fprintf(stderr, "fastnav-arm run: %s\n", error.c_str());
      rc = 2;
      return;
    }
    rc = cli::run_command(run_args, platform);
  });

  if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* c) { return c->check_name(argv[1]); }).empty()) {
    std::fprintf(stderr, "fastnav-arm: unknown command '%s' (commands: run, probe; see --help)\n", argv[1]);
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
