#pragma once
// ARIA / MobileSim .map files (ArMap's "2D-Map" text format), e.g.
//   2D-Map
//   MinPos: 0 0
//   MaxPos: 4000 3000
//   NumPoints: 2
//   NumLines: 1
//   Resolution: 100
//   Cairn: RobotHome 500 500 0 "" ICON "home"
//   LINES
//   0 0 4000 0
//   DATA
//   1000 1500
//   1010 1500
// Coordinates are integer millimetres, x right and y up. LINES holds "x1 y1 x2 y2" segments,
// DATA "x y" points (laser readings). Both are rasterised at LoadOptions::resolution_m
// (default 0.1 m): segments with a supercover rasteriser (no diagonal gaps), points as their
// cell, both lethal; every other cell is free. The grid covers MinPos..MaxPos, widened to
// LineMinPos..LineMaxPos when those are given (or the data's bounds when none is); the frame's
// origin is that lower-left corner, in metres, so a point's map-frame metres are its ARIA
// millimetres / 1000 (the pose MobileSim/AMRISim report on that map).
// Named points, `Cairn: TYPE X Y TH "description" ICON "name" ...` (X, Y mm, TH degrees; the
// quoted fields may hold blanks and " \ escapes), become LoadedMap::points: Goal and
// GoalWithHeading goals, Dock... docks, RobotHome and Home homes. Other Cairn types
// (ForbiddenLine, ...) and the header's other keywords (MapInfo:, Resolution: (the scan's, in
// mm), PointsAreSorted:, ...) are read past; "2D-Map-Ex..." first lines are accepted.
// NumPoints / NumLines, when present, must match the sections.
#include <string>
#include <string_view>

#include "fastnav/maps/load.hpp"

namespace fastnav::maps {

/// Parses ARIA map text. Errors read "line N: ..." (no file name).
/// Time O(text size + cells + the cells the segments cross); memory O(text size + cells).
hal::Result<LoadedMap> parse_aria_map(std::string_view text, const LoadOptions& options = {}) noexcept;

/// Reads and parses an ARIA .map file; errors read "path: line N: ...".
hal::Result<LoadedMap> load_aria_map(const std::string& path, const LoadOptions& options = {}) noexcept;

}  // namespace fastnav::maps
