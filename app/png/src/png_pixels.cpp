// PNG encoding on libpng's simplified API: no setjmp/longjmp error handling to get wrong, and
// libpng removes a file it failed to finish.
#include "fastnav/png/png_pixels.hpp"

#include <png.h>

#include <cstddef>
#include <limits>

namespace fastnav::png {

std::string write_png_pixels(const std::string& path, std::int32_t width, std::int32_t height, PngPixels layout,
                             const std::vector<std::uint8_t>& pixels) {
  if (width <= 0 || height <= 0) return "cannot write " + path + ": the image is empty";
  const int bpp = bytes_per_pixel(layout);
  if (width > std::numeric_limits<png_int_32>::max() / bpp) return "cannot write " + path + ": the image is too wide";
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(bpp);
  if (pixels.size() != expected) {
    return "cannot write " + path + ": " + std::to_string(pixels.size()) + " bytes of pixels for a " + std::to_string(width) +
           "x" + std::to_string(height) + " image that needs " + std::to_string(expected);
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = layout == PngPixels::grey ? PNG_FORMAT_GRAY : layout == PngPixels::grey_alpha ? PNG_FORMAT_GA : PNG_FORMAT_RGB;
  const png_int_32 stride = bpp * width;
  if (png_image_write_to_file(&png, path.c_str(), 0, pixels.data(), stride, nullptr) == 0) {
    std::string why = png.message[0] != '\0' ? png.message : "libpng failed";
    png_image_free(&png);
    return "cannot write " + path + ": " + why;
  }
  return {};
}

}  // namespace fastnav::png
