#pragma once
// The SIP a Pioneer-family robot running ARCOS sends for the model's current state, in the
// units of its own parameters, with the tail laid out as AMRISim sends it (see
// shared/pioneer/aria-client-amrisim-robot.hexlog).
#include <span>

#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/pioneer/robot_params.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::host_sim {

/// Fills a SIP from `model` (odometry, wheels, stall and bumpers, flags, battery) listing
/// `shots` (at most kMaxSipSonars are used), every value in `params`' units.
/// O(shots), allocates nothing.
pioneer::Sip sip_from_model(const PioneerModel& model, std::span<const SonarShot> shots,
                            const pioneer::RobotParams& params) noexcept;

}  // namespace fastnav::host_sim
