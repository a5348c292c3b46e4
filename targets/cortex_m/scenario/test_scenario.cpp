// The Cortex-M image's scenario on this machine: with the core's original FastAStar and
// Costmap and with the compact ones the image links, it must give exactly the figures the image
// checks (expected.hpp); and it must be a scenario worth running: the robot sensed the boxes
// its map lacked, replanned round them, arrived, and never walked into one.
#include <catch2/catch.hpp>

#include <string>

#include "expected.hpp"
#include "fastnav/core/compact_costmap.hpp"
#include "fastnav/core/compact_planner.hpp"
#include "fastnav/core/costmap.hpp"
#include "fastnav/core/planner.hpp"
#include "image_sizes.hpp"
#include "scenario.hpp"

using namespace fastnav;
using namespace fastnav::cortex_m;

namespace {

// Large objects in static storage, as on the target.
core::FastAStar<kRoomWidth, kRoomHeight> original_planner;
core::Costmap<kRoomWidth, kRoomHeight> original_costmap;
ImagePlanner compact_planner;
ImageCostmap compact_costmap;
core::OccupancyGrid<kRoomWidth, kRoomHeight> occupancy;
ImagePath path;
ImageChangeList occupancy_changes, cost_changes;

void require_expected(const ScenarioReport& r) {
  const Figures got = figures_of(r);
  for (std::size_t i = 0; i < kFigureCount; ++i) {
    INFO(got[i].name << " = " << got[i].value << ", expected " << kExpected[i].value);
    REQUIRE(std::string(got[i].name) == kExpected[i].name);
    CHECK(got[i].value == kExpected[i].value);
  }
}

}  // namespace

TEST_CASE("scenario: the original core types give the expected figures", "[scenario]") {
  const ScenarioReport r = run_paper_room(original_planner, original_costmap, occupancy, path.span(),
                                          occupancy_changes.span(), cost_changes.span());
  require_expected(r);
}

TEST_CASE("scenario: the image's compact types give the same figures", "[scenario]") {
  const ScenarioReport r = run_paper_room(compact_planner, compact_costmap, occupancy, path.span(),
                                          occupancy_changes.span(), cost_changes.span());
  require_expected(r);
}

TEST_CASE("scenario: it senses the unknown boxes, replans round them and arrives", "[scenario]") {
  const ScenarioReport r = run_paper_room(compact_planner, compact_costmap, occupancy, path.span(),
                                          occupancy_changes.span(), cost_changes.span());
  CHECK(r.first_plan.status == core::PlanStatus::found);
  CHECK(r.failed == core::PlanStatus::found);
  CHECK(r.arrived);
  CHECK(r.replans >= 1);
  CHECK(r.box_cells_lethal > 0);
  CHECK(r.truth_collisions == 0);
  // The detour costs more than the straight way the known map offered.
  CHECK(r.walked_cost_units > r.first_plan.cost_units);
}

TEST_CASE("scenario: the image's objects fit its RAM budget", "[scenario]") {
  // The image links these objects; its linker script gives data + bss + stack 64 KiB less the
  // fault record and fails the link beyond. Here: the same objects' sizes, on this machine's ABI.
  const std::size_t bytes = sizeof(ImagePlanner) + sizeof(ImageCostmap) + sizeof(occupancy) + sizeof(ImagePath) +
                            2 * sizeof(ImageChangeList);
  INFO("scenario objects: " << bytes << " bytes");
  CHECK(bytes + kImageStackBytes + kImageFaultRecordBytes <= kImageRamBytes);
}
