#pragma once
// Cell cost values and the integer step costs the planner charges for entering a cell.
// Values follow Nav2's costmap convention, so unknown and lethal are distinct, named sentinels.
#include <array>
#include <cstdint>

namespace fastnav::core {

using Cost = std::uint8_t;

namespace cost {
inline constexpr Cost free_space = 0;   ///< traversable at the base step cost
inline constexpr Cost max_level = 252;  ///< 1..252 are traversal cost levels (the paper's grey tiles)
inline constexpr Cost inscribed = 253;  ///< the robot's footprint would touch an obstacle: not traversable
inline constexpr Cost lethal = 254;     ///< an obstacle
inline constexpr Cost unknown = 255;    ///< never observed; the planner's options say how to treat it

constexpr bool is_level(Cost c) noexcept { return c <= max_level; }
}  // namespace cost

/// Integer path-cost units. A straight free step costs 985 and a diagonal free step 1393:
/// 1393/985 is a convergent of sqrt(2) (short of it by 3.6e-7, relative 2.6e-7), so
/// octile lengths come out 40x closer than the 1e-5 of published benchmark answers while all
/// arithmetic stays integral. A path of L cells costs at most L * 1393 * 16.75 units: uint32
/// holds any path of 184,000 cells at the highest cost level (longer ones report an overflow).
namespace step {
inline constexpr std::uint32_t straight = 985;
inline constexpr std::uint32_t diagonal = 1393;
inline constexpr double units_per_cell = 985.0;
/// Euclidean distance in these units: one cell of straight-line distance is 1393/sqrt(2), just
/// under 985, so that a diagonal run of n cells is at most 1393 n and the heuristic never
/// overestimates, however long the run.
inline constexpr double euclidean_units_per_cell = 1393.0 / 1.4142135623730951;
/// Relative amount by which a free diagonal step in these units falls short of sqrt(2).
inline constexpr double diagonal_relative_error = 2.6e-7;
/// A level-v cell multiplies the cost of entering it by (1 + v/16): level 16 costs 2x, level 252 ~16.75x.
inline constexpr std::uint32_t level_divisor = 16;
/// Marks a cell the planner may not enter in the step tables below.
inline constexpr std::uint32_t blocked = 0;

/// Cost of entering a cell of value `c` with a step of base cost `base` (0 if the cell is blocked).
/// O(1), constexpr, allocates nothing.
/// `unknown_cost` is what an unknown cell is treated as (cost::lethal to forbid it).
constexpr std::uint32_t enter_cost(std::uint32_t base, Cost c, Cost unknown_cost = cost::lethal) noexcept {
  if (c == cost::unknown) c = unknown_cost;
  if (!cost::is_level(c)) return blocked;
  return (base * (level_divisor + c) + level_divisor / 2) / level_divisor;
}

}  // namespace step

}  // namespace fastnav::core
