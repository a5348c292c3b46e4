// Run pictures as PNG files, through the shared encoder (png_pixels.cpp).
#include "fastnav/png/png_pixels.hpp"
#include "fastnav/render/run_picture.hpp"

namespace fastnav::render {

std::string write_png(const std::string& path, const Image& image) {
  return png::write_png_pixels(path, image.width(), image.height(), png::PngPixels::rgb, image.bytes());
}

std::string write_png(const std::string& path, const RunPicture& picture) {
  if (std::string why = check(picture); !why.empty()) return "cannot draw " + path + ": " + why;
  return write_png(path, rasterize(picture));
}

}  // namespace fastnav::render
