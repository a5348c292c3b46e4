// ROS map_server maps: the YAML's keys and their checks, path resolution, and whole maps (YAML
// + PGM or PNG) loaded cell for cell, with errors that name the YAML, the key and the image.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fastnav/maps/ros_map.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;

namespace {

const std::string good_yaml =
    "image: office.pgm\n"
    "resolution: 0.05\n"
    "origin: [-10.0, -5.5, 0.25]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

// good_yaml with one line replaced (or removed, with an empty replacement).
std::string with_line(const std::string& key, const std::string& replacement) {
  std::string out;
  std::size_t start = 0;
  while (start < good_yaml.size()) {
    const std::size_t end = good_yaml.find('\n', start) + 1;
    const std::string line = good_yaml.substr(start, end - start);
    out += line.rfind(key + ":", 0) == 0 ? replacement : line;
    start = end;
  }
  return out;
}

std::string error_of(const std::string& yaml) { return maps::parse_ros_map_yaml(yaml, "dir/map.yaml").error; }

}  // namespace

TEST_CASE("a map_server YAML gives the frame, the rule and the image beside it", "[ros][yaml]") {
  const auto r = maps::parse_ros_map_yaml(good_yaml, "/data/maps/office.yaml");
  REQUIRE(r.error == "");
  const maps::RosMapInfo& info = *r.value;
  CHECK(info.image == "office.pgm");
  CHECK(info.image_path == "/data/maps/office.pgm");
  CHECK(info.frame.resolution_m == 0.05);
  CHECK(info.frame.origin_x_m == -10.0);
  CHECK(info.frame.origin_y_m == -5.5);
  CHECK(info.frame.origin_yaw_rad == 0.25);
  CHECK_FALSE(info.rule.negate);
  CHECK(info.rule.occupied_thresh == 0.65);
  CHECK(info.rule.free_thresh == 0.196);
  CHECK(info.rule.mode == maps::RosMode::trinary);

  CHECK(maps::parse_ros_map_yaml(good_yaml, "office.yaml").value->image_path == "office.pgm");
  CHECK(maps::parse_ros_map_yaml(with_line("image", "image: /abs/map.png\n"), "dir/x.yaml").value->image_path == "/abs/map.png");
  // Block style, quoted values and unknown keys are all fine.
  const auto block = maps::parse_ros_map_yaml(
      "image: \"my map.png\"\nresolution: '0.1'\norigin:\n  - 1\n  - 2\n  - 0\nnegate: true\n"
      "occupied_thresh: 0.9\nfree_thresh: 0.1\nmode: scale\nsaved_by: somebody\n",
      "m/x.yaml");
  REQUIRE(block.error == "");
  CHECK(block.value->image_path == "m/my map.png");
  CHECK(block.value->frame.resolution_m == 0.1);
  CHECK(block.value->rule.negate);
  CHECK(block.value->rule.mode == maps::RosMode::scale);
}

TEST_CASE("negate and mode take map_server's spellings", "[ros][yaml]") {
  const auto negate_of = [](const std::string& v) {
    return maps::parse_ros_map_yaml(with_line("negate", "negate: " + v + "\n"), "m.yaml").value->rule.negate;
  };
  CHECK(negate_of("1"));
  CHECK_FALSE(negate_of("0"));
  CHECK(negate_of("true"));
  CHECK_FALSE(negate_of("false"));
  CHECK(negate_of("2"));  // map_server reads an int: any non-zero negates
  CHECK(maps::parse_ros_map_yaml(good_yaml + "mode: raw\n", "m.yaml").value->rule.mode == maps::RosMode::raw);
  CHECK(maps::parse_ros_map_yaml(good_yaml + "mode: trinary\n", "m.yaml").value->rule.mode == maps::RosMode::trinary);
}

TEST_CASE("a missing or bad key is an error naming the key and its line", "[ros][yaml]") {
  CHECK(error_of(with_line("origin", "")) == "missing key 'origin'");
  CHECK(error_of(with_line("free_thresh", "")) == "missing key 'free_thresh'");
  CHECK(error_of(with_line("image", "image: \"\"\n")) == "line 1: key 'image': expected a file name");
  CHECK(error_of(with_line("image", "image: [a, b]\n")) == "line 1: key 'image': expected a file name");
  CHECK(error_of(with_line("resolution", "resolution: -1\n")) == "line 2: key 'resolution': must be > 0, got '-1'");
  CHECK(error_of(with_line("resolution", "resolution: 0\n")) == "line 2: key 'resolution': must be > 0, got '0'");
  CHECK(error_of(with_line("resolution", "resolution: fine\n")) == "line 2: key 'resolution': expected a number, got 'fine'");
  CHECK(error_of(with_line("resolution", "resolution: .inf\n")) == "line 2: key 'resolution': must be finite, got '.inf'");
  CHECK(error_of(with_line("origin", "origin: [1, 2]\n")) == "line 3: key 'origin': expected [x, y, yaw]");
  CHECK(error_of(with_line("origin", "origin: [1, x, 0]\n")) == "line 3: key 'origin': expected a number, got 'x'");
  CHECK(error_of(with_line("negate", "negate: maybe\n")) == "line 4: key 'negate': expected 0, 1, true or false, got 'maybe'");
  CHECK(error_of(with_line("occupied_thresh", "occupied_thresh: 1.5\n")) ==
        "line 5: key 'occupied_thresh': must be <= 1, got '1.5'");
  CHECK(error_of(with_line("free_thresh", "free_thresh: -0.1\n")) == "line 6: key 'free_thresh': must be >= 0, got '-0.1'");
  CHECK(error_of(with_line("free_thresh", "free_thresh: 0.65\n")) ==
        "line 6: key 'free_thresh': must be below occupied_thresh ('0.65'), got '0.65'");
  CHECK(error_of(good_yaml + "mode: fancy\n") == "line 7: key 'mode': expected trinary, scale or raw, got 'fancy'");
  CHECK(error_of(good_yaml + "image: other.pgm\n") == "line 7: duplicate key 'image'");
}

TEST_CASE("YAML that is not a map_server mapping gives yaml-cpp's error with its place", "[ros][yaml]") {
  const std::string syntax = error_of("image: [unclosed\nresolution: 1\n");
  CHECK(syntax.rfind("line ", 0) == 0);
  CHECK(syntax.find(": YAML: ") != std::string::npos);
  CHECK(error_of("- image\n- resolution\n") == "line 1: expected a mapping of keys (image, resolution, ...)");
  CHECK(error_of("") == "the file has no keys");
  CHECK(error_of("just text") == "line 1: expected a mapping of keys (image, resolution, ...)");
  CHECK(error_of("? [a, b]\n: 1\n") == "line 1: a key must be a plain name");
  // yaml-cpp's depth guard stops deep nesting instead of the stack.
  const std::string deep = "image: " + std::string(5000, '[') + "\n";
  CHECK(error_of(deep).find("YAML: ") != std::string::npos);
}

TEST_CASE("a ROS map with a PGM loads cell for cell with its frame", "[ros][load]") {
  const maps::test::TempDir dir;
  dir.write("office.pgm", std::string{"P2\n3 2\n255\n0 254 205\n255 89 206\n"});
  const std::string yaml = dir.write("office.yaml", good_yaml);
  const auto r = maps::load_ros_map(yaml);
  REQUIRE(r.error == "");
  CHECK(r.value->format == maps::MapFormat::ros_yaml);
  CHECK(r.value->grid.width == 3);
  CHECK(r.value->grid.height == 2);
  CHECK(r.value->grid.cells == std::vector<fastnav::core::Cost>{cost::lethal, cost::free_space, cost::unknown, cost::free_space,
                                                                cost::lethal, cost::free_space});
  CHECK(r.value->frame.resolution_m == 0.05);
  CHECK(r.value->frame.origin_x_m == -10.0);
  CHECK(r.value->frame.origin_yaw_rad == 0.25);
}

TEST_CASE("a ROS map with a negated, scaled RGB PNG", "[ros][load]") {
  const maps::test::TempDir dir;
  maps::test::PngSpec png;
  png.width = 3;
  png.color_type = PNG_COLOR_TYPE_RGB;
  // Means 255, 0 and 127 (negated: 0, 255 and 128).
  png.rows = {255, 255, 255, 0, 0, 0, 100, 127, 154};
  dir.write("rgb.png", maps::test::encode_png(png));
  const std::string yaml = dir.write("rgb.yaml",
                                     "image: rgb.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n");
  const auto r = maps::load_ros_map(yaml);
  REQUIRE(r.error == "");
  fastnav::core::Cost level66 = 0;
  REQUIRE(maps::cost_of_ros_value(66, level66));
  CHECK(r.value->grid.cells == std::vector<fastnav::core::Cost>{cost::lethal, cost::free_space, level66});
}

TEST_CASE("a ROS map's errors name the YAML, and the image file when it is at fault", "[ros][load]") {
  const maps::test::TempDir dir;
  const std::string missing_image = dir.write("a.yaml", with_line("image", "image: nothere.pgm\n"));
  CHECK(maps::load_ros_map(missing_image).error ==
        missing_image + ": image 'nothere.pgm': " + dir.file("nothere.pgm") + ": cannot open file: No such file or directory");

  dir.write("cut.pgm", std::string{"P5\n4 4\n255\nabc"});
  const std::string bad_image = dir.write("b.yaml", with_line("image", "image: cut.pgm\n"));
  CHECK(maps::load_ros_map(bad_image).error ==
        bad_image + ": image 'cut.pgm': " + dir.file("cut.pgm") +
            ": truncated: 4x4 pixels need at least 16 bytes of pixel data, the file has 3");

  dir.write("raw.pgm", std::string{"P2\n1 1\n255\n180\n"});
  const std::string raw = dir.write("c.yaml", with_line("image", "image: raw.pgm\n") + "mode: raw\n");
  CHECK(maps::load_ros_map(raw).error ==
        raw + ": image " + dir.file("raw.pgm") +
            ": pixel (0, 0): raw value 180 is not an occupancy value (0..100, or 255 for unknown)");

  const std::string bad_yaml = dir.write("d.yaml", with_line("negate", "negate: [1]\n"));
  CHECK(maps::load_ros_map(bad_yaml).error == bad_yaml + ": line 4: key 'negate': expected 0, 1, true or false");

  const std::string no_file = dir.file("none.yaml");
  CHECK(maps::load_ros_map(no_file).error == no_file + ": cannot open file: No such file or directory");
}
