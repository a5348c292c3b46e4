#include <png.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "fastnav/render/palette.hpp"
#include "fastnav/render/run_picture.hpp"
#include "fastnav_test/p2dx_body.hpp"

using namespace fastnav;

namespace {

struct ReadBack {
  std::int32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  render::Rgb at(std::int32_t x, std::int32_t y) const {
    const std::size_t o = 3U * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[o], rgb[o + 1], rgb[o + 2]};
  }
};

// Reads a PNG with libpng itself, independently of the writer.
ReadBack read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()) != 0);
  png.format = PNG_FORMAT_RGB;
  ReadBack out;
  out.width = static_cast<std::int32_t>(png.width);
  out.height = static_cast<std::int32_t>(png.height);
  out.rgb.resize(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, out.rgb.data(), 0, nullptr) != 0);
  return out;
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("fastnav_render_") + std::to_string(getpid()) + "_" + name))
      .string();
}

}  // namespace

TEST_CASE("a paper-room run is written as a PNG of the right size and colours") {
  const scenarios::Scenario s = scenarios::paper_room(2, test::p2dx_body());
  render::RunPicture picture;
  picture.scenario = &s;
  picture.scale = 4;
  picture.trajectory = {{1.0F, 1.0F}, {1.0F, 3.0F}, {2.0F, 4.0F}};
  picture.paths = {{{1.0F, 1.0F}, {5.0F, 7.0F}}, {{1.0F, 1.0F}, {1.0F, 6.0F}, {5.0F, 7.0F}}};
  const std::string path = temp_path("room.png");
  REQUIRE(render::write_png(path, picture).empty());
  const ReadBack png = read_png(path);
  std::filesystem::remove(path);

  CHECK(png.width == 60 * 4);
  CHECK(png.height == 80 * 4);
  // A wall: the bottom-left cell (0, 0) is the bottom-left 4 x 4 pixels (+y is drawn up).
  CHECK(png.at(1, png.height - 2) == render::palette::known_wall);
  // Free space well away from everything: cell (50, 20).
  CHECK(png.at(50 * 4 + 1, png.height - 20 * 4 - 2) == render::palette::free_space);
  // The trajectory passes through (1.0, 2.0) m: pixel (40, 320 - 80).
  CHECK(png.at(40, png.height - 80) == render::palette::trajectory);
  // The goal marker covers the goal D = (5, 7) m: pixel (200, 320 - 280).
  CHECK(png.at(200, png.height - 280) == render::palette::goal_marker);
  CHECK(png.at(40, png.height - 40) == render::palette::start_marker);
  // The last path is strong green at (1.0, 5.0) m, the older one faint halfway along R->D.
  CHECK(png.at(40, png.height - 200) == render::palette::last_path);
  CHECK(png.at(120, png.height - 160) == render::palette::old_path);
  // O1 = [2.2, 2.8] x [3.0, 3.6]: red outline on its edge, hatched inside.
  CHECK(png.at(88, png.height - 130) == render::palette::unknown_obstacle_outline);
  const render::Rgb inside = png.at(106, png.height - 124);
  CHECK((inside == render::palette::unknown_obstacle_hatch || inside == render::palette::unknown_obstacle_fill));
}

TEST_CASE("sensed occupied cells are orange") {
  const scenarios::Scenario s = scenarios::paper_room(0, test::p2dx_body());
  auto occupancy = std::make_unique<core::OccupancyGrid<60, 80>>();
  REQUIRE(occupancy->reset(60, 80));
  // A reading from the middle of the room toward +x marks cells near 2 m ahead.
  core::SonarParams sonar;
  core::SonarReading reading;
  reading.range_m = 2.0F;
  reading.echo = true;
  core::CellList<4096> changes;
  core::CellSpan span = changes.span();
  for (int i = 0; i < 10; ++i) occupancy->integrate(s.frame, core::Pose2{{1.0F, 4.0F}, 0.0F}, reading, sonar, span);
  core::CellXY marked{-1, -1};
  for (std::int32_t y = 0; y < 80 && marked.x < 0; ++y)
    for (std::int32_t x = 0; x < 60; ++x)
      if (occupancy->state({x, y}) == core::CellState::occupied) {
        marked = {x, y};
        break;
      }
  REQUIRE(marked.x >= 0);
  render::RunPicture picture;
  picture.scenario = &s;
  picture.occupancy = occupancy.get();
  picture.scale = 2;
  const render::Image img = render::rasterize(picture);
  CHECK(img.width() == 120);
  CHECK(img.at(marked.x * 2, (79 - marked.y) * 2) == render::palette::sensed_occupied);
}

TEST_CASE("an unwritable path or a bad picture is an error, not a crash") {
  const scenarios::Scenario s = scenarios::paper_room(1, test::p2dx_body());
  render::RunPicture picture;
  picture.scenario = &s;
  const std::string error = render::write_png("/nonexistent-dir/fastnav/run.png", picture);
  CHECK_FALSE(error.empty());
  CHECK(error.find("/nonexistent-dir/fastnav/run.png") != std::string::npos);
  CHECK_FALSE(render::write_png(std::filesystem::temp_directory_path().string(), picture).empty());  // a directory

  render::RunPicture empty;
  CHECK_FALSE(render::write_png(temp_path("none.png"), empty).empty());
  picture.scale = 0;
  CHECK_FALSE(render::write_png(temp_path("zero.png"), picture).empty());
  CHECK_FALSE(std::filesystem::exists(temp_path("zero.png")));
}
