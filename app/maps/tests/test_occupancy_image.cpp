// map_server's pixel rule: thresholds (strict on both sides), negate, the three modes, how
// alpha and colour channels count, and the ROS value -> cost level mapping.
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "fastnav/maps/occupancy_image.hpp"

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;

namespace {

int grey_value(std::uint8_t v, const maps::OccupancyRule& rule) { return maps::ros_value(&v, 1, rule); }

int pixel_value(std::vector<std::uint8_t> samples, const maps::OccupancyRule& rule) {
  return maps::ros_value(samples.data(), static_cast<int>(samples.size()), rule);
}

maps::OccupancyRule rule_of(maps::RosMode mode, double occupied = 0.65, double free = 0.196, bool negate = false) {
  maps::OccupancyRule r;
  r.mode = mode;
  r.occupied_thresh = occupied;
  r.free_thresh = free;
  r.negate = negate;
  return r;
}

}  // namespace

TEST_CASE("trinary with ROS's default thresholds: the greys on each side of them", "[occupancy]") {
  const maps::OccupancyRule rule;  // trinary, 0.65, 0.196
  CHECK(grey_value(0, rule) == 100);
  CHECK(grey_value(89, rule) == 100);  // p = 166/255 = 0.651 > 0.65
  CHECK(grey_value(90, rule) == -1);   // p = 0.647
  CHECK(grey_value(205, rule) == -1);  // p = 50/255 = 0.19608, not below 0.196: map_saver's unknown grey
  CHECK(grey_value(206, rule) == 0);   // p = 0.192
  CHECK(grey_value(254, rule) == 0);   // map_saver's free grey
  CHECK(grey_value(255, rule) == 0);
}

TEST_CASE("a pixel exactly at a threshold is neither lethal nor free", "[occupancy]") {
  // Grey 204 gives p = 51/255 = 0.2 exactly, the same double as the literal 0.2.
  CHECK(grey_value(204, rule_of(maps::RosMode::trinary, 0.2, 0.1)) == -1);  // p > occupied is strict
  CHECK(grey_value(203, rule_of(maps::RosMode::trinary, 0.2, 0.1)) == 100);
  CHECK(grey_value(204, rule_of(maps::RosMode::trinary, 0.5, 0.2)) == -1);  // p < free is strict
  CHECK(grey_value(205, rule_of(maps::RosMode::trinary, 0.5, 0.2)) == 0);
}

TEST_CASE("negate swaps dark and light before the thresholds", "[occupancy]") {
  const auto rule = rule_of(maps::RosMode::trinary, 0.65, 0.196, true);
  CHECK(grey_value(0, rule) == 0);
  CHECK(grey_value(255, rule) == 100);
  CHECK(grey_value(50, rule) == -1);  // 255 - 50 = 205
  CHECK(grey_value(49, rule) == 0);
}

TEST_CASE("scale mode: the band between the thresholds becomes ROS values 1..99", "[occupancy]") {
  const auto rule = rule_of(maps::RosMode::scale);
  CHECK(grey_value(0, rule) == 100);
  CHECK(grey_value(255, rule) == 0);
  CHECK(grey_value(205, rule) == 1);   // ratio 0.00017
  CHECK(grey_value(128, rule) == 66);  // p = 0.49804, ratio 0.66528
  CHECK(grey_value(90, rule) == 98);   // p = 0.64706, ratio 0.99352
  // Grey 1 at occupied_thresh = 254/255 sits exactly on the threshold: ratio 1, value 99.
  CHECK(grey_value(1, rule_of(maps::RosMode::scale, 254.0 / 255.0, 1.0 / 255.0)) == 99);
}

TEST_CASE("ROS values map to cost levels 1..252, monotonic, and nothing else maps", "[occupancy]") {
  fastnav::core::Cost c = 0;
  REQUIRE(maps::cost_of_ros_value(0, c));
  CHECK(c == cost::free_space);
  REQUIRE(maps::cost_of_ros_value(100, c));
  CHECK(c == cost::lethal);
  REQUIRE(maps::cost_of_ros_value(-1, c));
  CHECK(c == cost::unknown);
  REQUIRE(maps::cost_of_ros_value(1, c));
  CHECK(c == 1);
  REQUIRE(maps::cost_of_ros_value(99, c));
  CHECK(c == 252);
  REQUIRE(maps::cost_of_ros_value(50, c));
  CHECK(c == 127);  // 1 + round(49 * 251 / 98) = 1 + 126
  fastnav::core::Cost previous = 0;
  for (int v = 1; v <= 99; ++v) {
    REQUIRE(maps::cost_of_ros_value(v, c));
    CHECK(c > previous);
    previous = c;
  }
  CHECK_FALSE(maps::cost_of_ros_value(101, c));
  CHECK_FALSE(maps::cost_of_ros_value(-2, c));
}

TEST_CASE("colour channels are averaged; alpha counts in trinary and only as 'transparent' in scale", "[occupancy]") {
  const auto trinary = rule_of(maps::RosMode::trinary);
  const auto scale = rule_of(maps::RosMode::scale);
  CHECK(pixel_value({0, 0, 255}, trinary) == 100);    // mean 85: p = 0.667
  CHECK(pixel_value({0, 255, 255}, trinary) == -1);   // mean 170: p = 0.333
  CHECK(pixel_value({255, 255, 255}, trinary) == 0);  // white
  // map_server averages alpha in with the colours in trinary mode (RGBA and grey + alpha alike).
  CHECK(pixel_value({255, 255, 255, 0}, trinary) == -1);  // mean 191.25: p = 0.25
  CHECK(pixel_value({255, 0}, trinary) == -1);            // grey + alpha is RGBA with R = G = B
  CHECK(pixel_value({255, 255}, trinary) == 0);
  CHECK(pixel_value({0, 0}, trinary) == 100);
  // Scale: only the colours are averaged; a fully transparent pixel in the band is unknown.
  CHECK(pixel_value({255, 255, 255, 0}, scale) == 0);
  CHECK(pixel_value({128, 0}, scale) == -1);
  CHECK(pixel_value({128, 1}, scale) == 66);  // map_server tests alpha < 1 on the byte: only 0 is transparent
  CHECK(pixel_value({128, 128, 128, 0}, scale) == -1);
  CHECK(pixel_value({0, 0}, scale) == 100);  // outside the band alpha does not matter
}

TEST_CASE("raw mode: the pixel is ROS's value, 255 reads as -1", "[occupancy]") {
  const auto raw = rule_of(maps::RosMode::raw);
  CHECK(grey_value(0, raw) == 0);
  CHECK(grey_value(100, raw) == 100);
  CHECK(grey_value(37, raw) == 37);
  CHECK(grey_value(255, raw) == -1);
  CHECK(grey_value(155, rule_of(maps::RosMode::raw, 0.65, 0.196, true)) == 100);  // negate: 255 - 155
  CHECK(pixel_value({100, 200}, raw) == 100);                                     // alpha is left out of the mean
}

TEST_CASE("occupancy_from_image: pixel (x, y) is cell (x, y), errors name the pixel", "[occupancy]") {
  maps::PixelImage im;
  im.width = 3;
  im.height = 2;
  im.channels = 1;
  im.samples = {255, 0, 205, 254, 89, 206};
  const auto g = maps::occupancy_from_image(im, maps::OccupancyRule{});
  REQUIRE(g.error == "");
  CHECK(g.value->width == 3);
  CHECK(g.value->height == 2);
  CHECK(g.value->cells == std::vector<fastnav::core::Cost>{cost::free_space, cost::lethal, cost::unknown, cost::free_space,
                                                           cost::lethal, cost::free_space});

  im.samples = {0, 100, 255, 1, 99, 101};
  const auto raw = maps::occupancy_from_image(im, rule_of(maps::RosMode::raw));
  CHECK_FALSE(raw);
  CHECK(raw.error == "pixel (2, 1): raw value 101 is not an occupancy value (0..100, or 255 for unknown)");
  im.samples[5] = 50;
  const auto raw_ok = maps::occupancy_from_image(im, rule_of(maps::RosMode::raw));
  REQUIRE(raw_ok.error == "");
  CHECK(raw_ok.value->cells == std::vector<fastnav::core::Cost>{cost::free_space, cost::lethal, cost::unknown, 1, 252, 127});

  im.samples.pop_back();
  CHECK(maps::occupancy_from_image(im, maps::OccupancyRule{}).error == "the image's samples do not match its size");
}

TEST_CASE("thresholds must be ordered inside [0, 1]", "[occupancy]") {
  CHECK(maps::check_thresholds(rule_of(maps::RosMode::trinary)).empty());
  CHECK(maps::check_thresholds(rule_of(maps::RosMode::trinary, 0.5, 0.5)) ==
        "thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1, got free_thresh 0.500000 and occupied_thresh 0.500000");
  CHECK_FALSE(maps::check_thresholds(rule_of(maps::RosMode::trinary, 1.5, 0.1)).empty());
  CHECK_FALSE(maps::check_thresholds(rule_of(maps::RosMode::trinary, 0.5, -0.1)).empty());
  maps::PixelImage im;
  im.width = im.height = 1;
  im.samples = {0};
  CHECK_FALSE(maps::occupancy_from_image(im, rule_of(maps::RosMode::scale, 0.2, 0.7)));
}
