#include "map_input.hpp"

#include <cmath>
#include <cstdio>

#include "fastnav/maps/core_grid.hpp"
#include "text_numbers.hpp"

namespace fastnav::cli {
namespace {

std::string copy_into_grid(MapInput& out) {
  const maps::GridMap& g = out.map.grid;
  if (g.width > kMaxMapSide || g.height > kMaxMapSide)
    return out.name + ": " + std::to_string(g.width) + "x" + std::to_string(g.height) + " is larger than this build's " +
           std::to_string(kMaxMapSide) + "x" + std::to_string(kMaxMapSide);
  if (maps::copy_to_grid(g, *out.grid) != core::GridStatus::ok) return out.name + ": cannot copy into the grid";
  return {};
}

}  // namespace

std::string load_map_file(const std::string& path, double resolution_m, MapInput& out) {
  maps::LoadOptions options;
  options.resolution_m = resolution_m;
  auto loaded = maps::load_map(path, options);
  if (!loaded) return loaded.error;
  out.map = std::move(*loaded.value);
  out.name = path;
  out.figure = false;
  return copy_into_grid(out);
}

std::string build_figure_map(const offline::FigureMapSpec& spec, MapInput& out) {
  if (std::string err = offline::check(spec); !err.empty()) return err;
  offline::FigureMap fm = offline::figure_map(spec);
  out.map = std::move(fm.map);
  out.name = "figure";
  out.figure = true;
  out.figure_start = fm.start;
  out.figure_goal = fm.goal;
  return copy_into_grid(out);
}

std::optional<core::CellXY> parse_point(const std::string& text, bool metres, const MapInput& in, std::string& error) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    error = "expects x,y, got '" + text + "'";
    return std::nullopt;
  }
  const std::string_view sv(text), xs = sv.substr(0, comma), ys = sv.substr(comma + 1);
  if (!metres) {
    core::CellXY c;
    if (parse_number(xs, c.x) && parse_number(ys, c.y)) return c;
    error = "expects x,y in whole cells (or metres with --metres), got '" + text + "'";
    return std::nullopt;
  }
  maps::PointM p;
  if (!parse_number(xs, p.x) || !parse_number(ys, p.y) || !std::isfinite(p.x) || !std::isfinite(p.y)) {
    error = "expects x,y in metres, got '" + text + "'";
    return std::nullopt;
  }
  // The navigator's own conversion (maps::to_core_grid's frame, cell y up), turned back into
  // the file's row: `fastnav run` and `fastnav-robot-sim` put the same numbers in the same
  // cell. Only a turned ROS map, which those refuse, goes through cell_at_m's rotation.
  if (!maps::check_core_frame(in.map.frame).empty()) return maps::cell_at_m(in.map.frame, in.map.grid.height, p);
  const core::CellXY c =
      maps::core_frame(in.map.frame).cell_of(core::Vec2{static_cast<float>(p.x), static_cast<float>(p.y)});
  return maps::core_cell(in.map.grid.height, c);
}

std::string to_string(core::CellXY c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "(%d,%d)", c.x, c.y);
  return buf;
}

}  // namespace fastnav::cli
