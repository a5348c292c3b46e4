#pragma once
// One entry point for every map format fastnav reads: Moving AI .map, ROS map_server (YAML +
// PGM/PNG), plain images (PNG, PGM) with a resolution, and ARIA/MobileSim .map (2D-Map).
// Errors are values: nothing here throws; a malformed file gives a message naming the file
// and, where there is one, the line or the field.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fastnav/maps/movingai.hpp"

namespace fastnav::maps {

enum class MapFormat : std::uint8_t { movingai, ros_yaml, image, aria };

/// Metres per cell of a map that does not say (Moving AI, plain images; ARIA's raster): the
/// paper's 10 cm cells, the same in every command.
inline constexpr double kDefaultResolutionM = 0.1;

/// Name as used on the command line and in JSON: "movingai", "ros", "image", "aria". O(1).
const char* to_string(MapFormat f) noexcept;

/// Where the grid sits in the map frame. Cells are x = column, y = row from the top-left (as
/// in Moving AI files); the map frame is ROS's: x right, y up, metres, with `origin` the
/// map-frame position of the lower-left corner of the bottom-left cell.
struct MapFrame {
  double resolution_m = 1.0;  ///< metres per cell edge
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  /// ROS's yaw: the grid is turned by it about the origin (counter-clockwise). cell_centre_m
  /// and cell_at_m honour it; every loader but ROS's sets 0.
  double origin_yaw_rad = 0.0;
};

/// A point in the map frame, metres.
struct PointM {
  double x = 0.0;
  double y = 0.0;
};

/// What a named point of a map is for (ARIA's Cairn lines; other formats have none).
enum class PointKind : std::uint8_t { goal, dock, home };

/// "goal", "dock", "home". O(1).
const char* to_string(PointKind k) noexcept;

/// A named point of a map: ARIA's `Cairn: Goal|GoalWithHeading X Y TH "" ICON "name"` (goal),
/// `Cairn: Dock...` (dock; Dock, DockLynx, ...), `Cairn: RobotHome|Home ...` (home).
struct MapPoint {
  PointKind kind = PointKind::goal;
  std::string type;          ///< the Cairn type as written, e.g. "GoalWithHeading"
  std::string name;          ///< the last quoted field, unescaped; may be empty or hold spaces
  PointM position;           ///< map-frame metres (ARIA's millimetres / 1000)
  double heading_deg = 0.0;  ///< counter-clockwise from the map's x axis
};

struct LoadedMap {
  GridMap grid;  ///< cells are core::Cost: free_space, levels 1..252, lethal, unknown
  MapFrame frame;
  MapFormat format = MapFormat::movingai;
  std::vector<MapPoint> points;  ///< named points in file order (ARIA maps only)
};

/// The first point of `kind` named `name` (exact, case-sensitive), or null. O(points).
const MapPoint* find_point(const LoadedMap& map, PointKind kind, std::string_view name) noexcept;
/// The first point of `kind`, or null. O(points).
const MapPoint* first_point(const LoadedMap& map, PointKind kind) noexcept;
/// The names of the points of `kind`, quoted and comma-separated ("'room1', 'Taller 2'"),
/// empty if there are none. O(points).
std::string point_names(const LoadedMap& map, PointKind kind);

struct LoadOptions {
  /// Empty: chosen from the file's first bytes ("\x89PNG" / "P1".."P6" image, "2D-Map" ARIA,
  /// "type octile" Moving AI), then its name (.yaml/.yml ROS; .png/.pgm/.pbm/.ppm/.pnm image).
  std::optional<MapFormat> format;
  /// Metres per cell for formats that do not carry it (Moving AI, plain images), and the
  /// cell size ARIA maps (millimetre coordinates) are rasterised into. 0: the default, 0.1 m
  /// for every format (kDefaultResolutionM). Must be finite and >= 0. ROS maps ignore it.
  double resolution_m = 0.0;
  /// Maps with more cells are refused before their cells are allocated: the memory bound.
  std::int64_t max_cells = std::int64_t{1} << 26;
};

/// Loads any supported map. Time and memory O(cells + file size); ARIA maps add the cells
/// their lines cross. Never throws; an unknown format or an unreadable file is an error
/// naming the file.
hal::Result<LoadedMap> load_map(const std::string& path, const LoadOptions& options = {}) noexcept;

/// A Moving AI or an ARIA map only, chosen by the first bytes ("type", "2D-Map") unless
/// options.format names one of them: the formats that need no library, for builds without the
/// image and YAML readers (fastnav-arm). Anything else is an error naming the file. As load_map
/// otherwise. Time and memory O(cells + file size).
hal::Result<LoadedMap> load_text_map(const std::string& path, const LoadOptions& options = {}) noexcept;

/// A plain image (PNG, PBM/PGM/PPM) as a map: ROS's default rule (trinary, 0.65 / 0.196, dark
/// = occupied), resolution options.resolution_m (default 0.1), origin 0.
/// Time and memory O(file size + pixels).
hal::Result<LoadedMap> load_image_map(const std::string& path, const LoadOptions& options = {}) noexcept;

/// Cell <-> map-frame metres with `frame`: the cell's centre, and the cell holding a point.
/// (Cells here are the file's: row 0 at the top. core_grid.hpp gives the navigator's.)
/// Centre of `cell` (which may lie outside the map) in the map frame. O(1).
PointM cell_centre_m(const MapFrame& frame, std::int32_t map_height, core::CellXY cell) noexcept;
/// The cell whose square holds `p` (a point on a lower or left edge belongs to that cell).
/// A point outside the map gives a cell outside it: check it against the grid. Coordinates
/// beyond the int32 range are clamped to it; a non-finite point or resolution gives
/// {INT32_MIN, INT32_MIN}. O(1).
core::CellXY cell_at_m(const MapFrame& frame, std::int32_t map_height, PointM p) noexcept;

}  // namespace fastnav::maps
