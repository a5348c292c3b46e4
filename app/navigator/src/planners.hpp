#pragma once
// The planners a navigator can replan with, sized for the largest map it takes.
#include <memory>

#include "fastnav/core/planner.hpp"
#include "fastnav/core/replanner.hpp"

namespace fastnav::nav::detail {

class Planners {
 public:
  static constexpr std::int32_t kMaxSide = 1024;
  Planners() : astar_(std::make_unique<core::FastAStar<kMaxSide, kMaxSide>>()), scratch_(*astar_) {}
  core::Replanner* from_scratch() noexcept { return &scratch_; }
  core::Replanner* incremental() noexcept { return &scratch_; }

 private:
  std::unique_ptr<core::FastAStar<kMaxSide, kMaxSide>> astar_;
  core::FromScratchReplanner scratch_;
};

}  // namespace fastnav::nav::detail
