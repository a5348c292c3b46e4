#pragma once
// Names of heuristics and connectivity on the command line and in JSON.
#include <map>
#include <string>

#include "fastnav/core/planner.hpp"

namespace fastnav::cli {
/// Accepted spellings, including the paper's: m, M(x,y)/max, D.S./diagonal, E, SQR.
const std::map<std::string, core::Heuristic>& heuristic_names();
core::Connectivity connectivity_from(int neighbours);
}  // namespace fastnav::cli
