// Image format by first bytes, and reading an image file.
#include "fastnav/maps/pixel_image.hpp"

#include <algorithm>

#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

bool looks_like_png(std::span<const std::uint8_t> b) {
  return b.size() >= 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G';
}
bool looks_like_pnm(std::span<const std::uint8_t> b) { return b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6'; }

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace

hal::Result<PixelImage> decode_image(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) noexcept {
  if (looks_like_png(bytes)) return decode_png(bytes, limits);
  if (looks_like_pnm(bytes)) return decode_pnm(bytes, limits);
  return detail::guard<PixelImage>([&] {
    return detail::fail<PixelImage>(
        bytes.empty() ? "file is empty: expected a PNG or PGM image"
                      : "not a PNG or PGM image: the file starts with " +
                            detail::quote({reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 8)}));
  });
}

hal::Result<PixelImage> load_image(const std::string& path, const DecodeLimits& limits) noexcept {
  return detail::guard_path<PixelImage>(path, [&] {
    std::string bytes;
    std::string error;
    if (!detail::read_file_bytes(path, bytes, error)) return detail::fail<PixelImage>(path + ": " + error);
    return detail::with_path(path, decode_image(as_bytes(bytes), limits));
  });
}

}  // namespace fastnav::maps
