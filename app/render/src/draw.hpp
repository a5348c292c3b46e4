#pragma once
// Internal: the few shapes a run picture needs, in pixel coordinates, clipped to the image.
#include <cstdint>

#include "fastnav/render/image.hpp"

namespace fastnav::render::draw {

struct Pixel {
  std::int32_t x = 0, y = 0;
};

/// A line of `thickness` pixels (a square brush) from a to b, Bresenham's walk.
void line(Image& img, Pixel a, Pixel b, std::int32_t thickness, Rgb c);
void disc(Image& img, Pixel centre, std::int32_t radius, Rgb c);
/// The outline of the rectangle [x0, x1) x [y0, y1), `thickness` pixels inward.
void rectangle_outline(Image& img, Pixel lo, Pixel hi, std::int32_t thickness, Rgb c);
/// 'R' or 'D' from a 5 x 7 bitmap, each bitmap pixel `size` x `size`, top-left at `at`.
void letter(Image& img, char ch, Pixel at, std::int32_t size, Rgb c);

}  // namespace fastnav::render::draw
