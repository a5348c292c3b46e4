// Fuzz target: image bytes through the PNG (libpng) and PBM/PGM/PPM (libnetpbm) decoders, from
// memory, then map_server's pixel rule in all three modes. Aborts if a decoded image or a grid
// breaks what the loaders rely on, so the fuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fastnav/core/cost.hpp"
#include "fastnav/maps/occupancy_image.hpp"
#include "fastnav/maps/pixel_image.hpp"

namespace {

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;

void check(bool ok) {
  if (!ok) std::abort();
}

void check_image(const fastnav::hal::Result<maps::PixelImage>& r, const maps::DecodeLimits& limits) {
  check(r.value.has_value() == r.error.empty());
  if (!r) return;
  const maps::PixelImage& im = *r.value;
  check(im.width >= 1 && im.height >= 1 && im.channels >= 1 && im.channels <= 4);
  const std::size_t pixels = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  check(pixels <= static_cast<std::size_t>(limits.max_pixels));
  check(im.samples.size() == pixels * static_cast<std::size_t>(im.channels));

  for (const maps::RosMode mode : {maps::RosMode::trinary, maps::RosMode::scale, maps::RosMode::raw}) {
    maps::OccupancyRule rule;
    rule.mode = mode;
    rule.negate = (im.samples[0] & 1U) != 0;
    const auto grid = maps::occupancy_from_image(im, rule);
    check(grid.value.has_value() == grid.error.empty());
    if (!grid) {
      check(mode == maps::RosMode::raw);  // only raw values can be invalid
      continue;
    }
    check(grid.value->width == im.width && grid.value->height == im.height && grid.value->cells.size() == pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      const fastnav::core::Cost c = grid.value->cells[i];
      if (mode == maps::RosMode::trinary) check(c == cost::free_space || c == cost::lethal || c == cost::unknown);
      check(c != cost::inscribed);
      // The grid is the per-pixel rule, cell for cell.
      fastnav::core::Cost expected = 0;
      check(maps::cost_of_ros_value(
          maps::ros_value(im.samples.data() + i * static_cast<std::size_t>(im.channels), im.channels, rule), expected));
      check(c == expected);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  const maps::DecodeLimits limits{std::int64_t{1} << 20};
  // The dispatcher sends PNG signatures to libpng and "P1".."P6" to libnetpbm.
  check_image(maps::decode_image(bytes, limits), limits);
  return 0;
}
