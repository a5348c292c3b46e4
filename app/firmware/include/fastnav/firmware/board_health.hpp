#pragma once
// What the host link's `health` reply says of the board: its control cycle's times, its RAM
// and stack, its resets. The composition root implements it (it knows the board); the host
// link's service only asks. Allocates nothing.
#include "fastnav/host_link/messages.hpp"

namespace fastnav::firmware {

class BoardHealth {
 public:
  virtual ~BoardHealth() = default;
  /// The figures now. O(1) but a stack high-water scan, O(stack).
  virtual host_link::Health health() const noexcept = 0;
};

}  // namespace fastnav::firmware
