#pragma once
// What a user says about the robot's parameters on the command line (`--robot-model NAME`,
// `--robot-params FILE`), checked and loaded before the robot is touched, and the CONFIG
// reply as named fields for reports. Host code: files and strings.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fastnav/pioneer/robot_params.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::pioneer {

struct ParamChoice {
  std::optional<RobotParams> model;  ///< the named model's entry; none: what the robot reports
  std::string file_text;             ///< the parameter file's text (empty: none)
  std::string source = "built-in";   ///< "built-in" or the parameter file's path
  std::string error;                 ///< one line naming the file, line and key, or the model
  bool ok() const { return error.empty(); }
};

/// Resolves the two options: an unknown model name is an error listing the known ones; the
/// file is read and checked in full (a malformed line is an error naming the file, the line
/// and the key). Either may be empty.
ParamChoice choose_params(const std::string& model, const std::string& params_file);

/// The built-in models' subclasses, comma-separated.
std::string model_names();

/// The CONFIG reply's fields in wire order: names as ARIA's ArRobotConfigPacketReader calls
/// them, values as text (strings in double quotes).
std::vector<std::pair<std::string, std::string>> config_fields(const ConfigReply& c);

}  // namespace fastnav::pioneer
