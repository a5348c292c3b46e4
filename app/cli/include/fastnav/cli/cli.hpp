#pragma once
// Entry point of the `fastnav` tool. Exit codes: 0 success, 1 a check failed (mismatch,
// disagreement), 2 bad usage or bad input (a malformed map, a missing file).
namespace fastnav::cli {
int run(int argc, char** argv);
}
