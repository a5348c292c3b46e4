#pragma once
// The model's time: microseconds of simulated time since the simulation began. The model is
// stepped by whoever runs it (the in-process backend, the emulator's loop, a test), never by a
// clock of its own, so it needs no HAL. It is the same integer as Micros, so the backend
// hands the model's times to the HAL unchanged (simulated_base.hpp checks that).
#include <cstdint>

namespace fastnav::host_sim {

using Micros = std::int64_t;

inline constexpr Micros kMicrosPerMilli = 1000;

}  // namespace fastnav::host_sim
