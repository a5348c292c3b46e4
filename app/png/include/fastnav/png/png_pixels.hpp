#pragma once
// The one PNG encoder of the project (libpng's simplified API), for raw 8-bit pixel rows:
// run pictures (RGB) and map images (grey, grey + alpha) both go through it. Depends on
// libpng only, so the map writers can use it without the rest of render.
#include <cstdint>
#include <string>
#include <vector>

namespace fastnav::render {

enum class PngPixels : std::uint8_t {
  grey,        ///< 1 byte a pixel
  grey_alpha,  ///< 2 bytes a pixel: grey, then alpha (255 opaque)
  rgb,         ///< 3 bytes a pixel
};

/// Bytes per pixel of a layout.
constexpr int bytes_per_pixel(PngPixels layout) noexcept {
  return layout == PngPixels::grey ? 1 : layout == PngPixels::grey_alpha ? 2 : 3;
}

/// Writes `width` x `height` pixels, rows top to bottom without padding, as an 8-bit PNG.
/// Empty on success, else "cannot write PATH: why". libpng removes a file it could not finish.
/// Time O(pixels); memory: libpng's row buffers only.
std::string write_png_pixels(const std::string& path, std::int32_t width, std::int32_t height, PngPixels layout,
                             const std::vector<std::uint8_t>& pixels);

}  // namespace fastnav::render
