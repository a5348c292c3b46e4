// The PNG writer, on libpng's simplified API: no setjmp/longjmp error handling to get wrong,
// and libpng removes a file it failed to finish.
#include <png.h>

#include "fastnav/render/run_picture.hpp"

namespace fastnav::render {

std::string write_png(const std::string& path, const Image& image) {
  if (image.width() <= 0 || image.height() <= 0) return "cannot write " + path + ": the image is empty";
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGB;
  const png_int_32 stride = 3 * image.width();
  if (png_image_write_to_file(&png, path.c_str(), 0, image.bytes().data(), stride, nullptr) == 0) {
    std::string why = png.message[0] != '\0' ? png.message : "libpng failed";
    png_image_free(&png);
    return "cannot write " + path + ": " + why;
  }
  return {};
}

std::string write_png(const std::string& path, const RunPicture& picture) {
  if (std::string why = check(picture); !why.empty()) return "cannot draw " + path + ": " + why;
  return write_png(path, rasterize(picture));
}

}  // namespace fastnav::render
