// PNG decoding with libpng's low-level API, because the simplified API converts 16-bit and
// gamma-tagged images in ways SDL_image (what map_server reads with) does not. libpng reports
// errors by longjmp, so the two functions that call into it hold only trivially destructible
// locals, and every buffer is allocated outside them.
#include <png.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "fastnav/maps/pixel_image.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

struct PngInput {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[200] = {};
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* in = static_cast<PngInput*>(png_get_error_ptr(png));
  std::snprintf(in->message, sizeof in->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp /*png*/, png_const_charp /*message*/) {}

void on_png_read(png_structp png, png_bytep out, png_size_t n) {
  auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (n > in->size - in->pos) png_error(png, "truncated: the file ends inside the image");
  std::memcpy(out, in->data + in->pos, n);
  in->pos += n;
}

struct PngHeader {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::size_t rowbytes = 0;
};

// Reads the chunks before the image data and sets SDL_image's transforms.
bool read_header(png_structp png, png_infop info, PngHeader& out) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_read_info(png, info);
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
  int interlace = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, &interlace, nullptr, nullptr);
  if (bit_depth == 16) png_set_strip_16(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) {
    png_set_palette_to_rgb(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  }
  if (interlace != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.width = width;
  out.height = height;
  out.channels = png_get_channels(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  out.rowbytes = png_get_rowbytes(png, info);
  return true;
}

bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ReadStruct(const ReadStruct&) = delete;
  ReadStruct& operator=(const ReadStruct&) = delete;
  explicit ReadStruct(PngInput& in) {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, on_png_error, on_png_warning);
    if (png != nullptr) info = png_create_info_struct(png);
  }
  ~ReadStruct() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

std::string libpng_error(const PngInput& in) {
  return in.message[0] != '\0' ? std::string{"libpng: "} + in.message : std::string{"libpng failed"};
}

hal::Result<PixelImage> decode(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) {
  constexpr std::size_t signature_bytes = 8;
  if (bytes.size() < signature_bytes || png_sig_cmp(bytes.data(), 0, signature_bytes) != 0) {
    return detail::fail<PixelImage>("not a PNG file (no PNG signature)");
  }
  PngInput in;
  in.data = bytes.data();
  in.size = bytes.size();
  ReadStruct rs(in);
  if (rs.png == nullptr || rs.info == nullptr) return detail::fail<PixelImage>("out of memory");
  png_set_read_fn(rs.png, &in, on_png_read);

  PngHeader h;
  if (!read_header(rs.png, rs.info, h)) return detail::fail<PixelImage>(libpng_error(in));
  const auto pixels = static_cast<std::uint64_t>(h.width) * h.height;
  if (h.width == 0 || h.height == 0) return detail::fail<PixelImage>("the image has no pixels");
  if (pixels > static_cast<std::uint64_t>(limits.max_pixels)) {
    return detail::fail<PixelImage>("image of " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                                    " pixels exceeds the limit of " + std::to_string(limits.max_pixels) + " pixels");
  }
  // Deflate expands at most ~1032:1 and a pixel takes at least one bit: a header claiming more
  // is lying (or the file is cut), and is refused before its buffer is allocated.
  constexpr std::uint64_t max_pixels_per_byte = 8 * 1100;
  if (pixels > max_pixels_per_byte * (bytes.size() + 1)) {
    return detail::fail<PixelImage>("truncated: " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                                    " pixels cannot be stored in " + std::to_string(bytes.size()) + " bytes");
  }
  if (h.bit_depth != 8 || h.channels < 1 || h.channels > 4 ||
      h.rowbytes != static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.channels)) {
    return detail::fail<PixelImage>("unsupported PNG layout: " + std::to_string(h.channels) + " channels of " +
                                    std::to_string(h.bit_depth) + " bits after expansion");
  }

  PixelImage image;
  image.width = static_cast<std::int32_t>(h.width);
  image.height = static_cast<std::int32_t>(h.height);
  image.channels = h.channels;
  image.samples.resize(static_cast<std::size_t>(pixels) * static_cast<std::size_t>(h.channels));
  std::vector<png_bytep> rows(h.height);
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = image.samples.data() + y * h.rowbytes;
  if (!read_rows(rs.png, rows.data())) return detail::fail<PixelImage>(libpng_error(in));
  return detail::success(std::move(image));
}

}  // namespace

hal::Result<PixelImage> decode_png(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) noexcept {
  return detail::guard<PixelImage>([&] { return decode(bytes, limits); });
}

}  // namespace fastnav::maps
