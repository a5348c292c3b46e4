// The image decoders on tiny hand-made files: every PNG colour type the maps use, bit depths,
// interlacing, Netpbm's plain and raw formats and maxvals, and clean errors for bad bytes.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "fastnav/maps/pixel_image.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
using maps::test::PngSpec;

namespace {

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

maps::PixelImage decoded(const std::vector<std::uint8_t>& bytes) {
  auto r = maps::decode_image(bytes);
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

maps::PixelImage decoded(const std::string& bytes) {
  auto r = maps::decode_image(bytes_of(bytes));
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> static_cast<unsigned>(shift)));
}

// A PNG of a signature, an IHDR claiming width x height (8-bit grey) with a valid CRC, and the
// start of an IDAT chunk: what libpng reads before the first row.
std::vector<std::uint8_t> png_header_only(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> chunk{'I', 'H', 'D', 'R'};
  append_u32(chunk, width);
  append_u32(chunk, height);
  chunk.insert(chunk.end(), {8, 0, 0, 0, 0});
  append_u32(out, 13);
  out.insert(out.end(), chunk.begin(), chunk.end());
  append_u32(out, static_cast<std::uint32_t>(crc32(0, chunk.data(), static_cast<uInt>(chunk.size()))));
  append_u32(out, 2);
  out.insert(out.end(), {'I', 'D', 'A', 'T'});
  return out;
}

}  // namespace

TEST_CASE("PNG: 8-bit grey, grey + alpha, RGB and RGBA keep their samples", "[image][png]") {
  PngSpec grey;
  grey.width = 3;
  grey.height = 2;
  grey.rows = {0, 128, 255, 1, 2, 3};
  const auto g = decoded(maps::test::encode_png(grey));
  CHECK(g.width == 3);
  CHECK(g.height == 2);
  CHECK(g.channels == 1);
  CHECK(g.samples == grey.rows);

  PngSpec ga = grey;
  ga.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  ga.width = 2;
  ga.height = 1;
  ga.rows = {10, 0, 200, 255};
  const auto a = decoded(maps::test::encode_png(ga));
  CHECK(a.channels == 2);
  CHECK(a.samples == ga.rows);

  PngSpec rgb = ga;
  rgb.color_type = PNG_COLOR_TYPE_RGB;
  rgb.rows = {1, 2, 3, 4, 5, 6};
  const auto c = decoded(maps::test::encode_png(rgb));
  CHECK(c.channels == 3);
  CHECK(c.samples == rgb.rows);

  PngSpec rgba = ga;
  rgba.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  rgba.rows = {1, 2, 3, 4, 5, 6, 7, 8};
  const auto d = decoded(maps::test::encode_png(rgba));
  CHECK(d.channels == 4);
  CHECK(d.samples == rgba.rows);
  CHECK(d.at(1, 0, 3) == 8);
}

TEST_CASE("PNG: 16-bit keeps the high byte, 1-bit grey scales to 0/255, no gamma", "[image][png]") {
  PngSpec wide;
  wide.width = 2;
  wide.bit_depth = 16;
  wide.rows = {0x12, 0x34, 0xff, 0x01};
  CHECK(decoded(maps::test::encode_png(wide)).samples == std::vector<std::uint8_t>{0x12, 0xff});

  PngSpec bits;
  bits.width = 10;
  bits.bit_depth = 1;
  bits.rows = {0b10110000, 0b01000000};
  CHECK(decoded(maps::test::encode_png(bits)).samples == std::vector<std::uint8_t>{255, 0, 255, 255, 0, 0, 0, 0, 0, 255});
}

TEST_CASE("PNG: a palette expands to RGB, or RGBA with tRNS; a grey colour key is ignored", "[image][png]") {
  PngSpec pal;
  pal.width = 3;
  pal.color_type = PNG_COLOR_TYPE_PALETTE;
  pal.palette = {{0, 0, 0}, {255, 255, 255}, {10, 20, 30}};
  pal.rows = {2, 1, 0};
  const auto p = decoded(maps::test::encode_png(pal));
  CHECK(p.channels == 3);
  CHECK(p.samples == std::vector<std::uint8_t>{10, 20, 30, 255, 255, 255, 0, 0, 0});

  pal.palette_alpha = {255, 0};
  const auto pa = decoded(maps::test::encode_png(pal));
  CHECK(pa.channels == 4);
  CHECK(pa.samples == std::vector<std::uint8_t>{10, 20, 30, 255, 255, 255, 255, 0, 0, 0, 0, 255});

  PngSpec keyed;
  keyed.width = 2;
  keyed.rows = {7, 9};
  keyed.grey_colour_key = true;
  keyed.key = 7;
  const auto k = decoded(maps::test::encode_png(keyed));
  CHECK(k.channels == 1);  // SDL_image makes this a colour key, which map_server never looks at
  CHECK(k.samples == keyed.rows);
}

TEST_CASE("PNG: an interlaced image decodes to the same samples", "[image][png]") {
  PngSpec plain;
  plain.width = 9;
  plain.height = 9;
  for (int i = 0; i < 81; ++i) plain.rows.push_back(static_cast<std::uint8_t>(i * 3));
  PngSpec adam7 = plain;
  adam7.interlaced = true;
  CHECK(decoded(maps::test::encode_png(adam7)).samples == plain.rows);
}

TEST_CASE("PNG: truncated, corrupt, lying or foreign bytes give clean errors", "[image][png]") {
  PngSpec spec;
  spec.width = 64;
  spec.height = 64;
  for (int i = 0; i < 64 * 64; ++i) spec.rows.push_back(static_cast<std::uint8_t>((i * 7919) % 251));
  const auto png = maps::test::encode_png(spec);

  const std::vector<std::uint8_t> cut(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2));
  const auto r1 = maps::decode_png(cut);
  CHECK_FALSE(r1);
  CHECK(r1.error == "libpng: truncated: the file ends inside the image");

  const std::vector<std::uint8_t> in_header(png.begin(), png.begin() + 20);
  CHECK(maps::decode_png(in_header).error == "libpng: truncated: the file ends inside the image");

  auto corrupt = png;
  corrupt[20] ^= 0x40U;  // inside IHDR: its CRC no longer matches
  const auto r2 = maps::decode_png(corrupt);
  CHECK_FALSE(r2);
  CHECK(r2.error.rfind("libpng: ", 0) == 0);

  CHECK(maps::decode_png(png_header_only(5000, 5000)).error == "truncated: 5000x5000 pixels cannot be stored in 41 bytes");
  CHECK(maps::decode_png(png_header_only(100000, 100000)).error ==
        "image of 100000x100000 pixels exceeds the limit of 67108864 pixels");
  CHECK(maps::decode_png(bytes_of("GIF89a")).error == "not a PNG file (no PNG signature)");
  CHECK(maps::decode_image(bytes_of("GIF89a....")).error == "not a PNG or PGM image: the file starts with 'GIF89a..'");
  CHECK(maps::decode_image({}).error == "file is empty: expected a PNG or PGM image");
}

TEST_CASE("PGM: plain (P2, with comments) and raw (P5) give the same samples", "[image][pnm]") {
  const auto p2 = decoded(std::string{"P2\n# a comment\n3 2\n255\n0 128 255\n 1 2\n3\n"});
  CHECK(p2.width == 3);
  CHECK(p2.height == 2);
  CHECK(p2.channels == 1);
  CHECK(p2.samples == std::vector<std::uint8_t>{0, 128, 255, 1, 2, 3});
  const auto p5 = decoded(std::string{"P5\n3 2\n255\n"} + std::string{'\0', '\x80', '\xff', '\x01', '\x02', '\x03'});
  CHECK(p5.samples == p2.samples);
}

TEST_CASE("PGM: maxvals other than 255 rescale, rounded; 16-bit samples too", "[image][pnm]") {
  CHECK(decoded(std::string{"P2\n3 1\n15\n0 7 15\n"}).samples == std::vector<std::uint8_t>{0, 119, 255});
  CHECK(decoded(std::string{"P5\n2 1\n65535\n"} + std::string{'\x01', '\x02', '\xff', '\xff'}).samples ==
        std::vector<std::uint8_t>{1, 255});
}

TEST_CASE("PBM and PPM: black is 0, white 255; PPM is RGB", "[image][pnm]") {
  CHECK(decoded(std::string{"P1\n3 1\n1 0 1\n"}).samples == std::vector<std::uint8_t>{0, 255, 0});
  CHECK(decoded(std::string{"P4\n3 1\n"} + std::string{'\xa0'}).samples == std::vector<std::uint8_t>{0, 255, 0});
  const auto ppm = decoded(std::string{"P6\n1 1\n255\nabc"});
  CHECK(ppm.channels == 3);
  CHECK(ppm.samples == std::vector<std::uint8_t>{'a', 'b', 'c'});
}

TEST_CASE("PGM: truncated, out-of-range or malformed files give clean errors", "[image][pnm]") {
  CHECK(maps::decode_pnm(bytes_of(std::string{"P5\n3 2\n255\n\x01\x02"})).error ==
        "truncated: 3x2 pixels need at least 6 bytes of pixel data, the file has 2");
  CHECK(maps::decode_pnm(bytes_of("P2\n2 1\n15\n15 16\n")).error == "row 1 of 1: libnetpbm: value out of bounds (16 > 15)");
  CHECK(maps::decode_pnm(bytes_of("P2\n2 1\n0\n0 0\n")).error.rfind("libnetpbm: ", 0) == 0);
  CHECK(maps::decode_pnm(bytes_of("P5\nabc\n")).error.rfind("libnetpbm: ", 0) == 0);
  CHECK(maps::decode_pnm(bytes_of("P5\n99999 99999\n255\n")).error ==
        "image of 99999x99999 pixels exceeds the limit of 67108864 pixels");
  CHECK(maps::decode_pnm(bytes_of("P7\nWIDTH 1\n")).error == "not a PBM, PGM or PPM file (expected 'P1'..'P6')");
  const maps::DecodeLimits small{4};
  CHECK(maps::decode_pnm(bytes_of("P2\n3 2\n255\n0 0 0 0 0 0\n"), small).error ==
        "image of 3x2 pixels exceeds the limit of 4 pixels");
}

TEST_CASE("load_image names the file in its errors", "[image]") {
  const maps::test::TempDir dir;
  const std::string missing = dir.file("missing.png");
  CHECK(maps::load_image(missing).error == missing + ": cannot open file: No such file or directory");
  const std::string bad = dir.write("bad.pgm", std::string{"P5\n2 2\n255\n\x01"});
  CHECK(maps::load_image(bad).error == bad + ": truncated: 2x2 pixels need at least 4 bytes of pixel data, the file has 1");
  const std::string good = dir.write("good.pgm", std::string{"P2 1 1 255 7\n"});
  const auto r = maps::load_image(good);
  REQUIRE(r.error == "");
  CHECK(r.value->samples == std::vector<std::uint8_t>{7});
}
