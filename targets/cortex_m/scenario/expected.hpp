#pragma once
// What the scenario (scenario.hpp) must report, computed on the host with the core's original
// FastAStar and Costmap (cortex_m_scenario_tests checks that both the original and the compact
// types give exactly these figures there, and under qemu-user on aarch64 and armhf), and checked
// by the Cortex-M image against what it computes itself.
#include <array>
#include <cstdint>

#include "scenario.hpp"

namespace fastnav::cortex_m {

struct Figure {
  const char* name;
  std::uint32_t value;
};
inline constexpr std::size_t kFigureCount = 18;
using Figures = std::array<Figure, kFigureCount>;

/// The report as named integers, in a fixed order.
inline Figures figures_of(const ScenarioReport& r) noexcept {
  return {{
      {"first_plan_status", static_cast<std::uint32_t>(r.first_plan.status)},
      {"first_plan_cost_units", r.first_plan.cost_units},
      {"first_plan_cells", r.first_plan.path_cells},
      {"first_plan_expansions", r.first_plan.expansions},
      {"last_plan_status", static_cast<std::uint32_t>(r.last_plan.status)},
      {"last_plan_cost_units", r.last_plan.cost_units},
      {"last_plan_cells", r.last_plan.path_cells},
      {"last_plan_expansions", r.last_plan.expansions},
      {"arrived", r.arrived ? 1U : 0U},
      {"replans", r.replans},
      {"sweeps", r.sweeps},
      {"cells_walked", r.cells_walked},
      {"walked_cost_units", r.walked_cost_units},
      {"truth_collisions", r.truth_collisions},
      {"occupied_cells", r.occupied_cells},
      {"box_cells_lethal", r.box_cells_lethal},
      {"costmap_hash", r.costmap_hash},
      {"occupancy_hash", r.occupancy_hash},
  }};
}

inline constexpr Figures kExpected{{
    {"first_plan_status", 0},
    {"first_plan_cost_units", 75420},
    {"first_plan_cells", 61},
    {"first_plan_expansions", 1101},
    {"last_plan_status", 0},
    {"last_plan_cost_units", 38217},
    {"last_plan_cells", 34},
    {"last_plan_expansions", 241},
    {"arrived", 1},
    {"replans", 1},
    {"sweeps", 31},
    {"cells_walked", 61},
    {"walked_cost_units", 75997},
    {"truth_collisions", 0},
    {"occupied_cells", 14},
    {"box_cells_lethal", 2},
    {"costmap_hash", 1019657840U},
    {"occupancy_hash", 2374560785U},
}};

}  // namespace fastnav::cortex_m
