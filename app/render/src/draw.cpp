#include "draw.hpp"

#include <array>
#include <cstdlib>

namespace fastnav::render::draw {

namespace {
void brush(Image& img, Pixel p, std::int32_t thickness, Rgb c) {
  const std::int32_t lo = -(thickness - 1) / 2, hi = thickness / 2;
  for (std::int32_t dy = lo; dy <= hi; ++dy)
    for (std::int32_t dx = lo; dx <= hi; ++dx) img.set(p.x + dx, p.y + dy, c);
}

// Rows top to bottom, bit 4 the leftmost column.
constexpr std::array<std::uint8_t, 7> kR{0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001};
constexpr std::array<std::uint8_t, 7> kD{0b11110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b11110};
}  // namespace

void line(Image& img, Pixel a, Pixel b, std::int32_t thickness, Rgb c) {
  // Far-off points (a path leaving the map) are skipped rather than walked pixel by pixel.
  constexpr std::int32_t far = 1 << 20;
  if (std::abs(a.x) > far || std::abs(a.y) > far || std::abs(b.x) > far || std::abs(b.y) > far) return;
  const std::int32_t dx = std::abs(b.x - a.x), dy = -std::abs(b.y - a.y);
  const std::int32_t sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
  std::int32_t err = dx + dy;
  Pixel p = a;
  for (;;) {
    brush(img, p, thickness, c);
    if (p.x == b.x && p.y == b.y) break;
    const std::int32_t e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      p.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      p.y += sy;
    }
  }
}

void disc(Image& img, Pixel centre, std::int32_t radius, Rgb c) {
  for (std::int32_t dy = -radius; dy <= radius; ++dy)
    for (std::int32_t dx = -radius; dx <= radius; ++dx)
      if (dx * dx + dy * dy <= radius * radius) img.set(centre.x + dx, centre.y + dy, c);
}

void rectangle_outline(Image& img, Pixel lo, Pixel hi, std::int32_t thickness, Rgb c) {
  for (std::int32_t y = lo.y; y < hi.y; ++y)
    for (std::int32_t x = lo.x; x < hi.x; ++x)
      if (x < lo.x + thickness || x >= hi.x - thickness || y < lo.y + thickness || y >= hi.y - thickness)
        img.set(x, y, c);
}

void letter(Image& img, char ch, Pixel at, std::int32_t size, Rgb c) {
  const std::array<std::uint8_t, 7>& rows = ch == 'R' ? kR : kD;
  for (std::int32_t row = 0; row < 7; ++row)
    for (std::int32_t col = 0; col < 5; ++col)
      if (((static_cast<unsigned>(rows[static_cast<std::size_t>(row)]) >> static_cast<unsigned>(4 - col)) & 1U) != 0U)
        for (std::int32_t y = 0; y < size; ++y)
          for (std::int32_t x = 0; x < size; ++x) img.set(at.x + col * size + x, at.y + row * size + y, c);
}

}  // namespace fastnav::render::draw
