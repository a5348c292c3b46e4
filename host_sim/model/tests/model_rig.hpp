#pragma once
// Shared set-up for the model tests: the built-in room and a model with its motors on.
#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::host_sim::test {

inline constexpr Micros kStep = 10 * kMicrosPerMilli;

/// The Pioneer 2DX of the robot table.
inline ModelParams p2dx_params() { return model_params_for(pioneer::pioneer_2dx().robot); }

inline ModelParams motors_on(ModelParams p = p2dx_params()) {
  p.motors_enabled = true;
  return p;
}

/// Runs `model` for `seconds` in 10 ms steps.
inline void run_for(PioneerModel& model, float seconds) {
  const auto steps = static_cast<int>(seconds * 100.0F + 0.5F);
  for (int i = 0; i < steps; ++i) model.step(kStep);
}

inline float deg(float d) { return core::deg_to_rad(d); }

}  // namespace fastnav::host_sim::test
