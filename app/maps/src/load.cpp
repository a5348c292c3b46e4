// load_map: which format a file is (first bytes, then name), and the plain-image and Moving AI
// loaders' frames. The formats' own loaders do the reading.
#include "fastnav/maps/load.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "fastnav/maps/aria_map.hpp"
#include "fastnav/maps/occupancy_image.hpp"
#include "fastnav/maps/pixel_image.hpp"
#include "fastnav/maps/ros_map.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

constexpr double default_resolution_m = kDefaultResolutionM;

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

// The first bytes of a file, or an error without the path.
bool read_head(const std::string& path, std::string& head, std::string& error) {
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot open file: " + std::generic_category().message(errno);
    return false;
  }
  std::array<char, 64> buf{};
  const std::size_t n = std::fread(buf.data(), 1, buf.size(), f.get());
  if (std::ferror(f.get()) != 0) {
    error = "cannot read file: " + std::generic_category().message(errno);
    return false;
  }
  head.assign(buf.data(), n);
  return true;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The first non-blank token of the text, skipping a UTF-8 byte order mark.
std::string_view first_token(std::string_view s) {
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  const std::size_t start = s.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return {};
  s.remove_prefix(start);
  return s.substr(0, s.find_first_of(" \t\r\n"));
}

std::optional<MapFormat> detect(const std::string& path, std::string_view head) {
  if (head.size() >= 4 && head.substr(0, 4) == "\x89PNG") return MapFormat::image;
  if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' &&
      std::isspace(static_cast<unsigned char>(head[2])) != 0) {
    return MapFormat::image;
  }
  const std::string_view token = first_token(head);
  if (token.substr(0, 6) == "2D-Map") return MapFormat::aria;
  if (token == "type") return MapFormat::movingai;
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return MapFormat::ros_yaml;
  if (ext == ".png" || ext == ".pgm" || ext == ".pbm" || ext == ".ppm" || ext == ".pnm") return MapFormat::image;
  return std::nullopt;
}

bool resolution_ok(double r) { return std::isfinite(r) && r >= 0.0; }

Loaded<LoadedMap> load_movingai(const std::string& path, const LoadOptions& options) {
  auto grid = load_movingai_map(path);
  if (!grid) return detail::fail<LoadedMap>(grid.error);
  if (static_cast<std::int64_t>(grid.value->cells.size()) > options.max_cells) {
    return detail::fail<LoadedMap>(path + ": map of " + std::to_string(grid.value->cells.size()) +
                                   " cells exceeds the limit of " + std::to_string(options.max_cells) + " cells");
  }
  LoadedMap m;
  m.grid = std::move(*grid.value);
  m.frame.resolution_m = options.resolution_m > 0.0 ? options.resolution_m : default_resolution_m;
  m.format = MapFormat::movingai;
  return detail::success(std::move(m));
}

Loaded<LoadedMap> load_image_as_map(const std::string& path, const LoadOptions& options) {
  auto image = load_image(path, DecodeLimits{options.max_cells});
  if (!image) return detail::fail<LoadedMap>(image.error);
  auto grid = occupancy_from_image(*image.value, OccupancyRule{});
  if (!grid) return detail::fail<LoadedMap>(path + ": " + grid.error);
  LoadedMap m;
  m.grid = std::move(*grid.value);
  m.frame.resolution_m = options.resolution_m > 0.0 ? options.resolution_m : default_resolution_m;
  m.format = MapFormat::image;
  return detail::success(std::move(m));
}

Loaded<LoadedMap> load(const std::string& path, const LoadOptions& options) {
  if (!resolution_ok(options.resolution_m)) {
    return detail::fail<LoadedMap>(path + ": resolution must be finite and >= 0 (0: the format's default), got " +
                                   std::to_string(options.resolution_m));
  }
  std::optional<MapFormat> format = options.format;
  if (!format) {
    std::string head;
    std::string error;
    if (!read_head(path, head, error)) return detail::fail<LoadedMap>(path + ": " + error);
    format = detect(path, head);
    if (!format) {
      return detail::fail<LoadedMap>(path +
                                     ": unknown map format: expected a Moving AI map ('type octile'), an ARIA map "
                                     "('2D-Map'), a ROS map_server .yaml, or a PNG/PGM image");
    }
  }
  switch (*format) {
    case MapFormat::movingai:
      return load_movingai(path, options);
    case MapFormat::ros_yaml:
      return load_ros_map(path, options);
    case MapFormat::image:
      return load_image_as_map(path, options);
    case MapFormat::aria:
      return load_aria_map(path, options);
  }
  return detail::fail<LoadedMap>(path + ": unknown map format");
}

}  // namespace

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

Loaded<LoadedMap> load_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] { return load(path, options); });
}

Loaded<LoadedMap> load_image_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] {
    if (!resolution_ok(options.resolution_m)) {
      return detail::fail<LoadedMap>(path + ": resolution must be finite and >= 0, got " + std::to_string(options.resolution_m));
    }
    return load_image_as_map(path, options);
  });
}

}  // namespace fastnav::maps
