#pragma once
// A hal::Clock on the host's steady clock, for tests that time real work (a controller's
// compute time, a link's silence).
#include <chrono>

#include "fastnav/hal/time.hpp"

namespace fastnav::test {

class SteadyClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

}  // namespace fastnav::test
