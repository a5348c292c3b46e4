// PBM/PGM/PPM decoding with Netpbm's libnetpbm. libnetpbm reports errors by longjmp to a global
// jmp_buf (netpbm_glue.hpp serialises its use), so the functions that call into the library
// hold only trivially destructible locals.
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

extern "C" {
#include <netpbm/pnm.h>
}

#include "fastnav/maps/pixel_image.hpp"
#include "file_bytes.hpp"
#include "netpbm_glue.hpp"

namespace fastnav::maps {
namespace {

struct PnmHeader {
  int cols = 0;
  int rows = 0;
  xelval maxval = 0;
  int format = 0;
};

bool read_header(std::FILE* f, PnmHeader& h) {
  jmp_buf jump;
  jmp_buf* previous = nullptr;
  pm_setjmpbufsave(&jump, &previous);
  if (setjmp(jump) != 0) {
    pm_setjmpbuf(previous);
    return false;
  }
  pnm_readpnminit(f, &h.cols, &h.rows, &h.maxval, &h.format);
  pm_setjmpbuf(previous);
  return true;
}

bool read_row(std::FILE* f, xel* row, const PnmHeader& h) {
  jmp_buf jump;
  jmp_buf* previous = nullptr;
  pm_setjmpbufsave(&jump, &previous);
  if (setjmp(jump) != 0) {
    pm_setjmpbuf(previous);
    return false;
  }
  pnm_readpnmrow(f, row, h.cols, h.maxval, h.format);
  pm_setjmpbuf(previous);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

// The fewest bytes the pixel data of `h` can take: the plain formats need a character a sample.
std::uint64_t min_data_bytes(const PnmHeader& h, std::uint64_t pixels, int channels) {
  const auto cols = static_cast<std::uint64_t>(h.cols);
  const auto rows = static_cast<std::uint64_t>(h.rows);
  switch (h.format) {
    case RPBM_FORMAT:
      return rows * ((cols + 7) / 8);
    case RPGM_FORMAT:
    case RPPM_FORMAT:
      return pixels * static_cast<std::uint64_t>(channels) * (h.maxval > 255 ? 2U : 1U);
    default:
      return pixels * static_cast<std::uint64_t>(channels);
  }
}

std::uint8_t to_8bit(xelval v, xelval maxval) {
  if (v > maxval) v = maxval;
  if (maxval == 255) return static_cast<std::uint8_t>(v);
  return static_cast<std::uint8_t>((static_cast<std::uint64_t>(v) * 255U + maxval / 2U) / maxval);
}

hal::Result<PixelImage> decode(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] < '1' || bytes[1] > '6') {
    return detail::fail<PixelImage>("not a PBM, PGM or PPM file (expected 'P1'..'P6')");
  }
  const auto lock = detail::lock_netpbm();
  // fmemopen reads the bytes in place; "r" never writes to them.
  const std::unique_ptr<std::FILE, FileCloser> f(
      fmemopen(const_cast<std::uint8_t*>(bytes.data()), bytes.size(), "r"));  // NOLINT: read-only stream
  if (!f) return detail::fail<PixelImage>("cannot open the bytes as a stream");

  PnmHeader h;
  if (!read_header(f.get(), h)) return detail::fail<PixelImage>(detail::netpbm_error());
  const int type = PNM_FORMAT_TYPE(h.format);
  if (type != PBM_TYPE && type != PGM_TYPE && type != PPM_TYPE) {
    return detail::fail<PixelImage>("only PBM, PGM and PPM images are supported");
  }
  if (h.cols <= 0 || h.rows <= 0) return detail::fail<PixelImage>("the image has no pixels");
  if (h.maxval == 0) return detail::fail<PixelImage>("maxval is 0");
  const int channels = type == PPM_TYPE ? 3 : 1;
  const auto pixels = static_cast<std::uint64_t>(h.cols) * static_cast<std::uint64_t>(h.rows);
  if (pixels > static_cast<std::uint64_t>(limits.max_pixels)) {
    return detail::fail<PixelImage>("image of " + std::to_string(h.cols) + "x" + std::to_string(h.rows) +
                                    " pixels exceeds the limit of " + std::to_string(limits.max_pixels) + " pixels");
  }
  const long header_end = std::ftell(f.get());
  const std::uint64_t available = header_end < 0 ? 0 : bytes.size() - static_cast<std::size_t>(header_end);
  const std::uint64_t needed = min_data_bytes(h, pixels, channels);
  if (needed > available) {
    return detail::fail<PixelImage>("truncated: " + std::to_string(h.cols) + "x" + std::to_string(h.rows) +
                                    " pixels need at least " + std::to_string(needed) + " bytes of pixel data, the file has " +
                                    std::to_string(available));
  }

  PixelImage image;
  image.width = h.cols;
  image.height = h.rows;
  image.channels = channels;
  image.samples.resize(static_cast<std::size_t>(pixels) * static_cast<std::size_t>(channels));
  std::vector<xel> row(static_cast<std::size_t>(h.cols));
  std::uint8_t* out = image.samples.data();
  for (int y = 0; y < h.rows; ++y) {
    if (!read_row(f.get(), row.data(), h)) {
      return detail::fail<PixelImage>("row " + std::to_string(y + 1) + " of " + std::to_string(h.rows) + ": " +
                                      detail::netpbm_error());
    }
    for (const xel& px : row) {
      if (channels == 3) {
        *out++ = to_8bit(PPM_GETR(px), h.maxval);
        *out++ = to_8bit(PPM_GETG(px), h.maxval);
        *out++ = to_8bit(PPM_GETB(px), h.maxval);
      } else {
        *out++ = to_8bit(PNM_GET1(px), h.maxval);
      }
    }
  }
  return detail::success(std::move(image));
}

}  // namespace

hal::Result<PixelImage> decode_pnm(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) noexcept {
  return detail::guard<PixelImage>([&] { return decode(bytes, limits); });
}

}  // namespace fastnav::maps
