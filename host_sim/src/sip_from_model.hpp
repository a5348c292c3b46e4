#pragma once
// The SIP a Pioneer 2DX running ARCOS sends for the model's current state, with the tail laid
// out as AMRISim sends it (see shared/pioneer/aria-client-amrisim-robot.hexlog).
#include <span>

#include "fastnav/host_sim/pioneer_model.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::host_sim {

/// Fills a SIP from `model` (odometry, wheels, stall and bumpers, flags, battery) listing
/// `shots` (at most kMaxSipSonars are used). O(shots), allocates nothing.
pioneer::Sip sip_from_model(const PioneerModel& model, std::span<const SonarShot> shots) noexcept;

}  // namespace fastnav::host_sim
