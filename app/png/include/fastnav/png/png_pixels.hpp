#pragma once
// The one PNG encoder of the project (libpng's simplified API), for raw 8-bit pixel rows:
// run pictures (RGB, app/render) and map images (grey, grey + alpha, app/maps' writers) both
// go through it. Its own library on libpng only, so maps and render share it and neither
// includes the other.
#include <cstdint>
#include <string>
#include <vector>

namespace fastnav::png {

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

}  // namespace fastnav::png
