#pragma once
// An 8-bit RGB raster, top row first: what a run is drawn into before it is written as a PNG.
#include <cstdint>
#include <vector>

namespace fastnav::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend constexpr bool operator==(Rgb, Rgb) noexcept = default;
};

class Image {
 public:
  Image() = default;
  /// A `width` x `height` image filled with `fill`. Allocates 3 bytes a pixel.
  Image(std::int32_t width, std::int32_t height, Rgb fill);

  std::int32_t width() const noexcept { return width_; }
  std::int32_t height() const noexcept { return height_; }
  bool contains(std::int32_t x, std::int32_t y) const noexcept { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Pixels outside the image are ignored, so shapes may run over the edge. O(1).
  void set(std::int32_t x, std::int32_t y, Rgb c) noexcept;
  /// Black outside the image. O(1).
  Rgb at(std::int32_t x, std::int32_t y) const noexcept;
  /// Rows top to bottom, 3 bytes a pixel.
  const std::vector<std::uint8_t>& bytes() const noexcept { return rgb_; }

 private:
  std::size_t offset(std::int32_t x, std::int32_t y) const noexcept {
    return 3U * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
  }
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace fastnav::render
