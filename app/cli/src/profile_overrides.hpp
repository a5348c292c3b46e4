#pragma once
// A profile's parameters from a configuration file and the command line, for `sim` and `run`.
#include <string>
#include <vector>

#include "fastnav/navigator/profile.hpp"

namespace fastnav::cli {

/// Applies the JSON object in `config_path` (when not empty), then every KEY=VALUE of `set`,
/// onto `profile`. Empty on success; otherwise the error names the option and the culprit.
std::string apply_profile_overrides(nav::Profile& profile, const std::string& config_path,
                                    const std::vector<std::string>& set);

}  // namespace fastnav::cli
