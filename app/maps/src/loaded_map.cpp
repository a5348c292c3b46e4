// The loaded map's names and its named points' look-ups (no file is read here).
#include <string>
#include <string_view>

#include "fastnav/maps/load.hpp"

namespace fastnav::maps {

const char* to_string(MapFormat f) noexcept {
  switch (f) {
    case MapFormat::movingai:
      return "movingai";
    case MapFormat::ros_yaml:
      return "ros";
    case MapFormat::image:
      return "image";
    case MapFormat::aria:
      return "aria";
  }
  return "?";
}

const char* to_string(PointKind k) noexcept {
  switch (k) {
    case PointKind::goal:
      return "goal";
    case PointKind::dock:
      return "dock";
    case PointKind::home:
      return "home";
  }
  return "?";
}

const MapPoint* find_point(const LoadedMap& map, PointKind kind, std::string_view name) noexcept {
  for (const MapPoint& p : map.points) {
    if (p.kind == kind && p.name == name) return &p;
  }
  return nullptr;
}

const MapPoint* first_point(const LoadedMap& map, PointKind kind) noexcept {
  for (const MapPoint& p : map.points) {
    if (p.kind == kind) return &p;
  }
  return nullptr;
}

std::string point_names(const LoadedMap& map, PointKind kind) {
  std::string out;
  for (const MapPoint& p : map.points) {
    if (p.kind != kind) continue;
    if (!out.empty()) out += ", ";
    out += "'" + p.name + "'";
  }
  return out;
}

}  // namespace fastnav::maps
