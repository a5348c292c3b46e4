#include "fastnav/render/image.hpp"

namespace fastnav::render {

Image::Image(std::int32_t width, std::int32_t height, Rgb fill)
    : width_(width > 0 ? width : 0), height_(height > 0 ? height : 0), rgb_(3U * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_)) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = fill.r;
    rgb_[i + 1] = fill.g;
    rgb_[i + 2] = fill.b;
  }
}

void Image::set(std::int32_t x, std::int32_t y, Rgb c) noexcept {
  if (!contains(x, y)) return;
  const std::size_t o = offset(x, y);
  rgb_[o] = c.r;
  rgb_[o + 1] = c.g;
  rgb_[o + 2] = c.b;
}

Rgb Image::at(std::int32_t x, std::int32_t y) const noexcept {
  if (!contains(x, y)) return {};
  const std::size_t o = offset(x, y);
  return {rgb_[o], rgb_[o + 1], rgb_[o + 2]};
}

}  // namespace fastnav::render
