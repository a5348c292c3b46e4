#pragma once
// Entry point of the `fastnav` tool. Exit codes: 0 success, 1 a check failed (mismatch,
// disagreement, a robot that could not be reached), 2 bad usage or bad input (a malformed map,
// a missing file, a malformed robot address).
#include "fastnav/cli/platform.hpp"

namespace fastnav::cli {
int run(int argc, char** argv, const Platform& platform);
}
