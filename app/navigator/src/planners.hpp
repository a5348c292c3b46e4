#pragma once
// The planners a navigator can replan with, sized for the largest map it takes: the fast A*
// from scratch (the paper's approach) and D* Lite, which repairs its last search.
#include <memory>

#include "fastnav/core/dstar_lite.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/core/replanner.hpp"
#include "fastnav/navigator/capacity.hpp"

namespace fastnav::nav::detail {

class Planners {
 public:
  static constexpr std::int32_t kMaxSide = kMaxMapSide;
  Planners() : astar_(std::make_unique<core::FastAStar<kMaxSide, kMaxSide>>()), scratch_(*astar_) {}
  core::Replanner* from_scratch() noexcept { return &scratch_; }
  /// The fast A* itself, for one-off searches beside the replanner's (it keeps no state).
  core::PlannerBase& astar() noexcept { return *astar_; }
  /// Allocated on first use (about 30 MB at kMaxMapSide a side).
  core::Replanner* incremental() {
    if (!dstar_) dstar_ = std::make_unique<core::DStarLite<kMaxSide, kMaxSide>>();
    dstar_->reset();
    return dstar_.get();
  }

 private:
  std::unique_ptr<core::FastAStar<kMaxSide, kMaxSide>> astar_;
  core::FromScratchReplanner scratch_;
  std::unique_ptr<core::DStarLite<kMaxSide, kMaxSide>> dstar_;
};

}  // namespace fastnav::nav::detail
