// A search drawn as the paper's figure: grey levels, obstacle borders, expanded cells, path.
#include <catch2/catch.hpp>

#include "fastnav/offline/search_picture.hpp"

using namespace fastnav;
using offline::search_palette::expanded_tint;

namespace {

constexpr std::int32_t kScale = 3;

render::Rgb pixel(const render::Image& img, core::CellXY c, std::int32_t dx = 1, std::int32_t dy = 1) {
  return img.at(c.x * kScale + dx, c.y * kScale + dy);
}

}  // namespace

TEST_CASE("search picture: levels as greys, obstacles with borders, expanded cells, path, ends") {
  // 6 x 5: a 3 x 3 obstacle at x 2..4, y 1..3 (its centre (3,2) is inside); levels along row 0.
  core::Grid<8, 8> g;
  REQUIRE(g.resize(6, 5) == core::GridStatus::ok);
  for (std::int32_t y = 1; y <= 3; ++y)
    for (std::int32_t x = 2; x <= 4; ++x) g.set({x, y}, core::cost::lethal);
  g.set({1, 0}, 16);
  g.set({2, 0}, 200);
  g.set({0, 2}, core::cost::unknown);
  offline::SearchPicture p;
  p.grid = g.view();
  p.scale = kScale;
  p.expanded.assign(30, false);
  p.expanded[4 * 6 + 2] = true;  // (2,4): on the path, which is drawn over it
  p.expanded[0 * 6 + 1] = true;  // (1,0): a level cell, expanded
  p.path = {{0, 4}, {1, 4}, {2, 4}, {3, 4}, {4, 4}};
  p.start = {0, 4};
  p.goal = {4, 4};
  REQUIRE(offline::check(p).empty());
  const render::Image img = offline::draw_search(p);
  REQUIRE(img.width() == 6 * kScale);
  REQUIRE(img.height() == 5 * kScale);

  CHECK(pixel(img, {5, 0}) == offline::search_palette::free_space);
  CHECK(pixel(img, {3, 2}) == offline::search_palette::obstacle);         // inside the obstacle
  CHECK(pixel(img, {2, 1}) == offline::search_palette::obstacle_border);  // beside free cells
  CHECK(pixel(img, {0, 2}) == offline::search_palette::unknown);
  // Row 0 of the map is the top row of the picture; every pixel of a cell has its colour.
  CHECK(pixel(img, {2, 0}, 0, 0) == offline::level_colour(200));
  CHECK(pixel(img, {2, 0}, 2, 2) == offline::level_colour(200));
  // Greys darken with the level.
  CHECK(offline::level_colour(1) == offline::search_palette::lightest_level);
  CHECK(offline::level_colour(core::cost::max_level) == offline::search_palette::darkest_level);
  CHECK(offline::level_colour(200).r < offline::level_colour(16).r);
  CHECK(offline::level_colour(16).r < offline::search_palette::free_space.r);
  // An expanded cell keeps its grey under the tint.
  const render::Rgb tinted = pixel(img, {1, 0});
  CHECK(tinted != offline::level_colour(16));
  CHECK(tinted.b < offline::level_colour(16).b);
  CHECK(tinted.r >= offline::level_colour(16).r);
  CHECK(pixel(img, {0, 0}) == offline::search_palette::free_space);  // not expanded
  // The path over everything; start and goal over the path, 9 x 9 pixels centred on their
  // cells (3 x 3 cells at this scale), clipped at the picture's edge.
  CHECK(pixel(img, {2, 4}) == offline::search_palette::path);
  CHECK(offline::marker_side(kScale) == 9);
  CHECK(offline::marker_side(16) == 16);
  std::size_t start_pixels = 0, goal_pixels = 0;
  for (std::int32_t y = 0; y < img.height(); ++y)
    for (std::int32_t x = 0; x < img.width(); ++x) {
      start_pixels += img.at(x, y) == offline::search_palette::start ? 1U : 0U;
      goal_pixels += img.at(x, y) == offline::search_palette::goal ? 1U : 0U;
    }
  CHECK(start_pixels == 6 * 6);  // pixels -3..5 x 9..17 of an 18 x 15 picture
  CHECK(goal_pixels == 9 * 6);   // 9..17 x 9..17
  CHECK(pixel(img, {1, 3}) == offline::search_palette::start);
  CHECK(pixel(img, {3, 3}, 2, 2) == offline::search_palette::goal);
}

TEST_CASE("search picture: default scale and refusals") {
  CHECK(offline::default_scale(100, 80) == 8);
  CHECK(offline::default_scale(531, 425) == 1);
  CHECK(offline::default_scale(10, 5) == 16);
  CHECK(offline::default_scale(5000, 10) == 1);
  core::Grid<8, 8> g;
  REQUIRE(g.resize(4, 4) == core::GridStatus::ok);
  offline::SearchPicture p;
  CHECK_FALSE(offline::check(p).empty());  // no map
  p.grid = g.view();
  CHECK(offline::check(p).empty());
  p.scale = 0;
  CHECK_FALSE(offline::check(p).empty());
  CHECK(offline::draw_search(p).width() == 0);
  p.scale = 2;
  p.expanded.assign(15, false);
  CHECK_FALSE(offline::check(p).empty());
}
