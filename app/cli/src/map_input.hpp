#pragma once
// Where `fastnav plan` and `fastnav sweep` get their map and query: a map file of any format
// maps::load_map reads, or the paper's figure map built in memory; and start and goal written
// "x,y" in cells (x = column, y = row from the top-left) or in map-frame metres.
#include <optional>
#include <string>

#include "fastnav/maps/load.hpp"
#include "fastnav/offline/figure_map.hpp"
#include "workspace.hpp"

namespace fastnav::cli {

struct MapInput {
  maps::LoadedMap map;
  std::string name;  ///< the file's path, or "figure"
  bool figure = false;
  /// The figure map's own start and goal (the files have none).
  core::CellXY figure_start, figure_goal;
  std::unique_ptr<WorkGrid> grid = std::make_unique<WorkGrid>();  ///< the map, copied for the planners
};

/// Loads `path` with maps::load_map (`resolution_m`: metres per cell for formats without one;
/// 0 the format's default) and copies it into the work grid. Empty on success, else the
/// message to print (it names the file).
std::string load_map_file(const std::string& path, double resolution_m, MapInput& out);
/// Builds the figure map of `spec` into `out`. Empty on success, else why not.
std::string build_figure_map(const offline::FigureMapSpec& spec, MapInput& out);

/// Parses "x,y": two integers (cells) or, with `metres`, two numbers in the map frame turned
/// into the cell that holds the point, as the navigator's frame (maps::core_frame) finds it. A point outside the map gives a cell outside it (the
/// planner answers start_outside / goal_outside). Nothing on malformed text; `error` says why.
std::optional<core::CellXY> parse_point(const std::string& text, bool metres, const MapInput& in, std::string& error);

/// "(x,y)".
std::string to_string(core::CellXY c);

}  // namespace fastnav::cli
