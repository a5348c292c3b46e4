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

}  // namespace fastnav::cli
