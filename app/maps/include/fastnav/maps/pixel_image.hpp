#pragma once
// Map images decoded to 8-bit samples: PNG through libpng, PBM/PGM/PPM (P1..P6) through
// Netpbm's libnetpbm. What a pixel means for a map is occupancy_image.hpp's business; this only
// decodes. Errors are values; nothing here throws, and a header that claims more pixels than
// the bytes could hold is refused before anything is allocated for it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fastnav/maps/movingai.hpp"

namespace fastnav::maps {

/// 8-bit samples, rows top to bottom, pixels left to right, `channels` samples a pixel:
/// 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (alpha 255 = opaque).
struct PixelImage {
  std::int32_t width = 0;
  std::int32_t height = 0;
  int channels = 1;
  std::vector<std::uint8_t> samples;
  /// Sample `c` of pixel (x, y); no bounds check beyond the vector's. O(1).
  std::uint8_t at(std::int32_t x, std::int32_t y, int c = 0) const noexcept {
    return samples[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                       static_cast<std::size_t>(channels) +
                   static_cast<std::size_t>(c)];
  }
};

struct DecodeLimits {
  /// Images with more pixels are refused (the memory bound: channels bytes a pixel).
  std::int64_t max_pixels = std::int64_t{1} << 26;
};

/// Decodes a PNG the way ROS map_server's image library (SDL_image) sees it: 16-bit samples
/// keep their high byte, 1/2/4-bit grey is scaled to 0..255, grey + alpha stays 2 channels,
/// a tRNS colour key is ignored, no gamma correction. A palette image is expanded to RGB (RGBA
/// if it has transparency). Errors ("not a PNG file", "truncated: ...", libpng's message)
/// carry no file name. Time O(file size + pixels); memory O(pixels).
hal::Result<PixelImage> decode_png(std::span<const std::uint8_t> bytes, const DecodeLimits& limits = {}) noexcept;

/// Decodes a Netpbm image: PBM (P1/P4: black 0, white 255), PGM (P2/P5) as grey, PPM (P3/P6)
/// as RGB; a maxval other than 255 is rescaled to 0..255 (rounded). PAM (P7) is refused.
/// Errors carry libnetpbm's message, no file name. Time O(file size + pixels); memory O(pixels).
/// libnetpbm keeps its error handler in globals, so calls are serialised by a mutex.
hal::Result<PixelImage> decode_pnm(std::span<const std::uint8_t> bytes, const DecodeLimits& limits = {}) noexcept;

/// PNG or Netpbm, chosen by the first bytes ("\x89PNG", "P1".."P6"); anything else is an error
/// naming what the first bytes are not.
hal::Result<PixelImage> decode_image(std::span<const std::uint8_t> bytes, const DecodeLimits& limits = {}) noexcept;

/// Reads and decodes an image file; errors read "path: ...". Time O(file size + pixels).
hal::Result<PixelImage> load_image(const std::string& path, const DecodeLimits& limits = {}) noexcept;

}  // namespace fastnav::maps
