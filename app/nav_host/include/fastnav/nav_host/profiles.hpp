#pragma once
// The profiles by name and their parameters by key, for the command line and configuration
// files (host code: the controller takes a plain nav::Profile). The names and keys are the
// CLI's contract.
#include <optional>
#include <string>

#include "fastnav/navigator/profile.hpp"

namespace fastnav::nav_host {

/// "fastnav", "m1" or "m2"; nothing for another name.
std::optional<nav::Profile> named_profile(const std::string& name);
/// The names of the settable parameters, for help texts.
std::string profile_parameter_names();
/// Sets one parameter by name ("max_speed_mps", "action_limiters", ...); the error text is
/// empty on success and names the key or the bad value otherwise.
std::string set_parameter(nav::Profile& profile, const std::string& key, const std::string& value);
/// "max_speed_mps 1.5 -> 1 (the robot's maximum speed)", for logs and reports.
std::string to_string(const nav::ProfileClamp& clamp);

}  // namespace fastnav::nav_host
