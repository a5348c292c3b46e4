// The bare-metal image of the static core: the paper-room scenario (scenario/scenario.hpp) with
// the compact planner and costmap in static storage, its figures checked against those the
// host computed (scenario/expected.hpp), printed through semihosting with the image's RAM use.
// Exit status: 0 every figure as expected, 1 a mismatch.
#include "expected.hpp"
#include "image_sizes.hpp"
#include "scenario.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;

// Everything the scenario works on, in .bss: no heap exists.
ImagePlanner planner;
ImageCostmap costmap;
core::OccupancyGrid<kRoomWidth, kRoomHeight> occupancy;
ImagePath path;
ImageChangeList occupancy_changes, cost_changes;

}  // namespace

int fastnav_main() noexcept {
  Line().text("fastnav cortex-m: paper room ").number(kRoomWidth).text(" x ").number(kRoomHeight)
      .text(", compact fast A* (").number(static_cast<std::uint32_t>(kImageOpenSlots)).text(" open slots) + costmap + occupancy").emit();
  const ScenarioReport report =
      run_paper_room(planner, costmap, occupancy, path.span(), occupancy_changes.span(), cost_changes.span());
  const Figures got = figures_of(report);
  std::uint32_t mismatches = 0;
  for (std::size_t i = 0; i < kFigureCount; ++i) {
    const bool ok = got[i].value == kExpected[i].value;
    mismatches += ok ? 0U : 1U;
    Line line;
    line.text("  ").text(got[i].name).text(" ").number(got[i].value);
    if (!ok) line.text("  MISMATCH, expected ").number(kExpected[i].value);
    line.emit();
  }
  const RamFigures ram = ram_figures();
  Line().text("fastnav cortex-m: RAM data ").number(ram.data_bytes).text(" + bss ").number(ram.bss_bytes)
      .text(" + stack ").number(ram.stack_bytes).text(" = ").number(ram.total_bytes).text(" bytes of ")
      .number(static_cast<std::uint32_t>(kImageRamBytes)).text("; stack used ").number(ram.stack_used_bytes).emit();
  Line().text("fastnav cortex-m: ").text(mismatches == 0 ? "PASS" : "FAIL").text(", ").number(mismatches)
      .text(" mismatches of ").number(static_cast<std::uint32_t>(kFigureCount)).text(" figures").emit();
  return mismatches == 0 ? 0 : 1;
}
