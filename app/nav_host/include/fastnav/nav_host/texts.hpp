#pragma once
// The controller's values as the sentences logs, reports and JSON print (host code). The
// sentences are a contract: tests, the README and scripts read them.
#include <cstdint>
#include <string>

#include "fastnav/navigator/events.hpp"
#include "fastnav/navigator/navigator.hpp"

namespace fastnav::nav_host {

/// Why the run ended, as one sentence; empty for EndCause::none.
std::string describe(const nav::EndReason& reason);
/// Why start() refused `setup`, as one sentence (`max_side`: the storage's capacity); empty
/// for StartError::none.
std::string describe(nav::StartError error, const nav::NavigatorSetup& setup, std::int32_t max_side);
/// The trace line of an event: "t=   1.20 ( 1.50,  3.00) plan from (15,30): found, ...";
/// empty for an event that has no line (path_adopted).
std::string trace_line(const nav::NavEvent& event);

}  // namespace fastnav::nav_host
