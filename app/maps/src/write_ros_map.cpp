// A map_server map: the YAML through yaml-cpp's emitter, the image through libnetpbm (PGM) or
// app/png's PNG encoder.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <csetjmp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <system_error>
#include <vector>

extern "C" {
#include <netpbm/pgm.h>
}

#include "fastnav/maps/map_writers.hpp"
#include "fastnav/maps/occupancy_image.hpp"
#include "fastnav/png/png_pixels.hpp"
#include "file_bytes.hpp"
#include "netpbm_glue.hpp"

namespace fastnav::maps {
namespace {

// map_saver's greys and thresholds for trinary maps.
constexpr std::uint8_t trinary_free = 254;
constexpr std::uint8_t trinary_lethal = 0;
constexpr std::uint8_t trinary_unknown = 205;
constexpr double saver_occupied_thresh = 0.65;
constexpr double saver_free_thresh = 0.196;
constexpr std::uint8_t raw_unknown = 255;

bool is_valid(const GridMap& g) {
  return g.width > 0 && g.height > 0 && g.cells.size() == static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
}

// The ROS value (1..99) whose level is nearest to `level`.
int nearest_ros_value(core::Cost level) {
  int best = 1;
  int best_distance = 1 << 30;
  for (int v = 1; v <= 99; ++v) {
    core::Cost c = 0;
    cost_of_ros_value(v, c);
    const int d = std::abs(static_cast<int>(c) - static_cast<int>(level));
    if (d < best_distance) {
      best = v;
      best_distance = d;
    }
  }
  return best;
}

std::vector<std::uint8_t> pixels_of(const GridMap& g, RosMode mode) {
  std::vector<std::uint8_t> out(g.cells.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const core::Cost c = g.cells[i];
    const bool blocked = c == core::cost::lethal || c == core::cost::inscribed;
    if (mode == RosMode::trinary) {
      out[i] = c == core::cost::unknown ? trinary_unknown : blocked ? trinary_lethal : trinary_free;
    } else {
      out[i] = c == core::cost::unknown      ? raw_unknown
               : blocked                     ? std::uint8_t{100}
               : c == core::cost::free_space ? std::uint8_t{0}
                                             : static_cast<std::uint8_t>(nearest_ros_value(c));
    }
  }
  return out;
}

bool write_pgm_rows(std::FILE* f, const GridMap& g, const std::vector<std::uint8_t>& pixels, gray* row) {
  jmp_buf jump;
  jmp_buf* previous = nullptr;
  pm_setjmpbufsave(&jump, &previous);
  if (setjmp(jump) != 0) {
    pm_setjmpbuf(previous);
    return false;
  }
  pgm_writepgminit(f, g.width, g.height, 255, 0);
  for (std::int32_t y = 0; y < g.height; ++y) {
    const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
    for (std::int32_t x = 0; x < g.width; ++x) row[x] = pixels[base + static_cast<std::size_t>(x)];
    pgm_writepgmrow(f, row, g.width, 255, 0);
  }
  pm_setjmpbuf(previous);
  return true;
}

std::string write_pgm(const std::string& path, const GridMap& g, const std::vector<std::uint8_t>& pixels) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return "cannot write " + path + ": " + std::generic_category().message(errno);
  std::vector<gray> row(static_cast<std::size_t>(g.width));
  std::string error;
  {
    const auto lock = detail::lock_netpbm();
    if (!write_pgm_rows(f, g, pixels, row.data())) error = "cannot write " + path + ": " + detail::netpbm_error();
  }
  if (std::ferror(f) != 0 && error.empty()) error = "cannot write " + path + ": " + std::generic_category().message(errno);
  if (std::fclose(f) != 0 && error.empty()) error = "cannot write " + path + ": " + std::generic_category().message(errno);
  if (!error.empty()) std::remove(path.c_str());
  return error;
}

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc{} ? std::string(buf, end) : std::string{"nan"};
}

std::string yaml_text(const std::string& image, const MapFrame& frame, RosMode mode) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "image" << YAML::Value << image;
  out << YAML::Key << "resolution" << YAML::Value << number(frame.resolution_m);
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << number(frame.origin_x_m)
      << number(frame.origin_y_m) << number(frame.origin_yaw_rad) << YAML::EndSeq;
  out << YAML::Key << "negate" << YAML::Value << 0;
  out << YAML::Key << "occupied_thresh" << YAML::Value << number(saver_occupied_thresh);
  out << YAML::Key << "free_thresh" << YAML::Value << number(saver_free_thresh);
  out << YAML::Key << "mode" << YAML::Value << to_string(mode);
  out << YAML::EndMap;
  return std::string{out.c_str()} + "\n";
}

std::string write(const std::string& yaml_path, const GridMap& grid, const MapFrame& frame, const RosWriteOptions& options) {
  if (!is_valid(grid)) return "cannot write " + yaml_path + ": the grid is empty or its cells do not match its size";
  if (!std::isfinite(frame.resolution_m) || frame.resolution_m <= 0.0 || !std::isfinite(frame.origin_x_m) ||
      !std::isfinite(frame.origin_y_m) || !std::isfinite(frame.origin_yaw_rad)) {
    return "cannot write " + yaml_path + ": the frame needs a finite resolution > 0 and a finite origin";
  }
  bool has_levels = false;
  for (const core::Cost c : grid.cells) has_levels = has_levels || (c != core::cost::free_space && core::cost::is_level(c));
  const RosMode mode = has_levels ? RosMode::raw : RosMode::trinary;

  const std::filesystem::path yaml(yaml_path);
  std::filesystem::path image = yaml;
  image.replace_extension(options.image == RosImageFormat::png ? ".png" : ".pgm");
  if (image == yaml) return "cannot write " + yaml_path + ": the YAML would overwrite its own image (give it a .yaml name)";
  const std::vector<std::uint8_t> pixels = pixels_of(grid, mode);
  const std::string image_error =
      options.image == RosImageFormat::png
          ? png::write_png_pixels(image.string(), grid.width, grid.height, png::PngPixels::grey, pixels)
          : write_pgm(image.string(), grid, pixels);
  if (!image_error.empty()) return image_error;

  std::ofstream out(yaml_path, std::ios::binary | std::ios::trunc);
  out << yaml_text(image.filename().string(), frame, mode);
  out.close();
  if (!out) return "cannot write " + yaml_path + ": " + std::generic_category().message(errno);
  return {};
}

}  // namespace

std::string write_ros_map(const std::string& yaml_path, const GridMap& grid, const MapFrame& frame,
                          const RosWriteOptions& options) noexcept {
  return detail::guard_write(yaml_path, [&] { return write(yaml_path, grid, frame, options); });
}

}  // namespace fastnav::maps
