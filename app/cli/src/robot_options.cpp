#include "robot_options.hpp"

namespace fastnav::cli {

void add_robot_choice(CLI::App& command, RobotChoice& choice) {
  command
      .add_option("--robot-model", choice.model,
                  "decode the robot as this model of the table (p2dx, p2de, p3dx, p3dx-sh, p3at, amigo, ...) "
                  "whatever subclass it reports")
      ->option_text("NAME");
  command
      .add_option("--robot-params", choice.params_file,
                  "an ARIA parameter file (.p) whose values override the built-in entry of the subclass it names "
                  "(or of --robot-model, or of the robot's own subclass)")
      ->option_text("FILE");
}

void add_robot_link_options(CLI::App& command, RobotChoice& choice) {
  add_robot_choice(command, choice);
  command
      .add_option("--connect-timeout", choice.connect_timeout_s,
                  "keep opening the link and retrying the handshake for up to S seconds before giving up (default 10)")
      ->option_text("S")
      ->check(CLI::Range(0.1, 86400.0).description("a number of seconds from 0.1 to 86400"));
}

}  // namespace fastnav::cli
