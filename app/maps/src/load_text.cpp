// The text formats, Moving AI and ARIA: they need no library (no yaml-cpp, libpng or netpbm),
// so fastnav-arm reads them too. load_map hands these two formats here.
#include <cmath>
#include <optional>
#include <string>

#include "fastnav/maps/aria_map.hpp"
#include "fastnav/maps/load.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

hal::Result<LoadedMap> load_movingai(const std::string& path, const LoadOptions& options) {
  auto grid = load_movingai_map(path);
  if (!grid) return detail::fail<LoadedMap>(grid.error);
  if (static_cast<std::int64_t>(grid.value->cells.size()) > options.max_cells) {
    return detail::fail<LoadedMap>(path + ": map of " + std::to_string(grid.value->cells.size()) +
                                   " cells exceeds the limit of " + std::to_string(options.max_cells) + " cells");
  }
  LoadedMap m;
  m.grid = std::move(*grid.value);
  m.frame.resolution_m = options.resolution_m > 0.0 ? options.resolution_m : kDefaultResolutionM;
  m.format = MapFormat::movingai;
  return detail::success(std::move(m));
}

hal::Result<LoadedMap> load_text(const std::string& path, const LoadOptions& options) {
  if (!std::isfinite(options.resolution_m) || options.resolution_m < 0.0) {
    return detail::fail<LoadedMap>(path + ": resolution must be finite and >= 0 (0: the format's default), got " +
                                   std::to_string(options.resolution_m));
  }
  std::optional<MapFormat> format = options.format;
  if (!format) {
    std::string head;
    std::string error;
    if (!detail::read_file_head(path, head, error)) return detail::fail<LoadedMap>(path + ": " + error);
    const std::string_view token = detail::first_token(head);
    if (token.substr(0, 6) == "2D-Map") {
      format = MapFormat::aria;
    } else if (token == "type") {
      format = MapFormat::movingai;
    }
  }
  if (format == MapFormat::movingai) return load_movingai(path, options);
  if (format == MapFormat::aria) return load_aria_map(path, options);
  return detail::fail<LoadedMap>(path + ": not a Moving AI map ('type octile') or an ARIA map ('2D-Map'), the formats "
                                        "this program reads");
}

}  // namespace

hal::Result<LoadedMap> load_text_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] { return load_text(path, options); });
}

}  // namespace fastnav::maps
