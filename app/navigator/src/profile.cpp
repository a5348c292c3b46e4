#include "fastnav/navigator/profile.hpp"

#include <algorithm>

namespace fastnav::nav {

ProfileClamps clamp_to_robot(Profile& profile, const core::MotionLimits& limits) noexcept {
  ProfileClamps lowered;
  const auto clamp = [&](float& value, float bound, const char* key, const char* what) {
    if (!(bound > 0.0F) || value <= bound || lowered.count >= lowered.items.size()) return;
    lowered.items[lowered.count++] = ProfileClamp{key, what, value, bound};
    value = bound;
  };
  clamp(profile.max_speed_mps, limits.max_speed_mps, "max_speed_mps", "maximum speed");
  clamp(profile.max_turn_rate_deg_s, limits.max_turn_rate_deg_s, "max_turn_rate_deg_s", "maximum turn rate");
  const float decel = limits.trans_decel_mps2 > 0.0F ? limits.trans_decel_mps2 : limits.trans_accel_mps2;
  clamp(profile.accel_mps2, std::min(limits.trans_accel_mps2 > 0.0F ? limits.trans_accel_mps2 : decel, decel),
        "accel_mps2", "acceleration");
  const float rot_decel = limits.rot_decel_deg_s2 > 0.0F ? limits.rot_decel_deg_s2 : limits.rot_accel_deg_s2;
  clamp(profile.rot_accel_deg_s2, std::min(limits.rot_accel_deg_s2 > 0.0F ? limits.rot_accel_deg_s2 : rot_decel, rot_decel),
        "rot_accel_deg_s2", "rotational acceleration");
  return lowered;
}

}  // namespace fastnav::nav
