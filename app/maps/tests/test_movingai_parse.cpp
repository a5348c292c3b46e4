// Parsing of small hand-written inputs: the accepted forms, the error messages, the tolerance
// rule and copy_to_grid.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fastnav/maps/movingai.hpp"

namespace maps = fastnav::maps;
namespace core = fastnav::core;

namespace {

constexpr const char* tiny_map =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    "..@.\n"
    ".T..\n"
    "GS.W\n";

// A file in the temp directory, removed when the test ends.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("fastnav_maps_test_" + name)) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

}  // namespace

TEST_CASE("a small map parses into row-major free and lethal cells", "[movingai][map]") {
  const auto r = maps::parse_movingai_map(tiny_map);
  REQUIRE(r.error == "");
  REQUIRE(r);
  const maps::GridMap& m = *r.value;
  CHECK(m.width == 4);
  CHECK(m.height == 3);
  REQUIRE(m.cells.size() == 12);
  const char* rows[] = {"..@.", ".T..", "GS.W"};
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 4; ++x) {
      const char c = rows[y][x];
      const bool free = c == '.' || c == 'G' || c == 'S';
      CHECK(m.at(x, y) == (free ? core::cost::free_space : core::cost::lethal));
      CHECK(m.cells[static_cast<std::size_t>(y * 4 + x)] == m.at(x, y));
    }
  }
  CHECK(m.at(-1, 0) == core::cost::lethal);
  CHECK(m.at(4, 0) == core::cost::lethal);
  CHECK(m.at(0, 3) == core::cost::lethal);
}

TEST_CASE("map header order, CRLF and trailing blank lines", "[movingai][map]") {
  const auto swapped = maps::parse_movingai_map("type octile\nwidth 2\nheight 1\nmap\n.@\n");
  REQUIRE(swapped);
  CHECK(swapped.value->width == 2);
  CHECK(swapped.value->height == 1);

  const auto crlf = maps::parse_movingai_map("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n\r\n\n");
  REQUIRE(crlf.error == "");
  CHECK(crlf.value->at(1, 0) == core::cost::lethal);

  const auto no_final_newline = maps::parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n.@");
  CHECK(no_final_newline);
  const auto spaced = maps::parse_movingai_map("type  octile \nheight\t1\nwidth 2  \nmap\n.@\n");
  CHECK(spaced);
}

TEST_CASE("scenario fields, versions and decimals", "[movingai][scen]") {
  const auto r = maps::parse_movingai_scen(
      "version 1\n"
      "3\tmaps/dao/x.map\t49\t48\t1\t11\t48\t47\t62.1543\n"
      "\n"
      "4\tmaps/dao/x.map\t49\t48\t0\t0\t0\t0\t0\n");
  REQUIRE(r.error == "");
  REQUIRE(r.value->queries.size() == 2);
  const auto& q = r.value->queries[0];
  CHECK(q.bucket == 3);
  CHECK(q.map_name == "maps/dao/x.map");
  CHECK(q.map_width == 49);
  CHECK(q.map_height == 48);
  CHECK(q.start == core::CellXY{1, 11});
  CHECK(q.goal == core::CellXY{48, 47});
  CHECK(q.optimal == Approx(62.1543));
  CHECK(q.decimals == 4);
  CHECK(r.value->queries[1].decimals == 0);
  CHECK(r.value->queries[1].optimal == 0.0);

  const auto old = maps::parse_movingai_scen("version 1.0\r\n0 a.map 10 10 1 2 3 4 5.25\r\n");
  REQUIRE(old);
  CHECK(old.value->version_major == 1);
  CHECK(old.value->version_minor == 0);
  CHECK(old.value->queries[0].decimals == 2);

  const auto lenient = maps::parse_movingai_scen("\n  version\t2.5  \n");
  REQUIRE(lenient);
  CHECK(lenient.value->version_major == 2);
  CHECK(lenient.value->version_minor == 5);
  CHECK(lenient.value->queries.empty());
}

TEST_CASE("scenario tolerance: relative 1e-5 or half the last printed decimal", "[movingai][scen]") {
  maps::ScenarioQuery q;
  q.optimal = 244.95;  // version 1.0: "%.2f"
  q.decimals = 2;
  CHECK(maps::scen_tolerance(q) == Approx(0.005 + 1e-9).epsilon(1e-12));
  // The true length behind "241.25" in AR0011SR is 241.25483 (0.00483 off).
  CHECK(std::abs(241.254834 - 241.25) <= maps::scen_tolerance(maps::ScenarioQuery{0, "", 1, 1, {}, {}, 241.25, 2}));

  q.optimal = 1007.22;  // 1e-5 relative (0.0100722) beats half a unit (0.005)
  CHECK(maps::scen_tolerance(q) == Approx(1007.22e-5 + 1e-9).epsilon(1e-12));

  q.optimal = 2.82843;  // version 1: six significant digits
  q.decimals = 5;
  CHECK(maps::scen_tolerance(q) == Approx(2.82843e-5 + 1e-9).epsilon(1e-12));
  CHECK(std::abs(2.0 * std::sqrt(2.0) - 2.82843) <= maps::scen_tolerance(q));
  CHECK_FALSE(std::abs(2.82845 - 2.82843) > maps::scen_tolerance(q));
  CHECK(std::abs(2.8285 - 2.82843) > maps::scen_tolerance(q));

  q.optimal = 0.1;  // half a unit (5e-6) beats 1e-5 relative (1e-6)
  CHECK(maps::scen_tolerance(q) == Approx(5e-6 + 1e-9).epsilon(1e-12));

  q.optimal = 7;  // "7" in a version 1 file is 7.00000: relative only, so 7.414 cannot pass
  q.decimals = 0;
  CHECK(maps::scen_tolerance(q) == Approx(7e-5 + 1e-9).epsilon(1e-12));
  CHECK(std::abs(7.414 - 7.0) > maps::scen_tolerance(q));
}

namespace {

struct Bad {
  const char* what;
  const char* text;
  const char* error;  // expected substring
};

constexpr const char* header_3x2 = "type octile\nheight 2\nwidth 3\nmap\n";

}  // namespace

TEST_CASE("malformed maps give an error naming the line", "[movingai][map][errors]") {
  const std::string h = header_3x2;
  const std::string cases[][3] = {
      {"empty file", "", "file is empty"},
      {"bad type", "type tile\nheight 1\nwidth 1\nmap\n.\n", "line 1: expected 'type octile'"},
      {"no type line", "height 1\nwidth 1\nmap\n.\n", "line 1: expected 'type octile'"},
      {"header cut short", "type octile\nheight 2\n", "line 3: file ends in the header"},
      {"unknown key", "type octile\nheight 2\ndepth 3\nmap\n", "line 3: expected 'height H' or 'width W'"},
      {"duplicate key", "type octile\nheight 2\nheight 3\nmap\n", "line 3: duplicate 'height'"},
      {"negative height", "type octile\nheight -5\nwidth 3\nmap\n", "line 2: height must be 1..65535, got '-5'"},
      {"zero width", "type octile\nheight 2\nwidth 0\nmap\n", "line 3: width must be 1..65535, got '0'"},
      {"huge width", "type octile\nheight 2\nwidth 65536\nmap\n", "line 3: width must be 1..65535"},
      {"overflowing width", "type octile\nheight 2\nwidth 99999999999999999999999\nmap\n", "width must be 1..65535"},
      {"too many cells", "type octile\nheight 65535\nwidth 65535\nmap\n",
       "line 3: map of 65535x65535 cells exceeds the limit of 67108864 cells"},
      {"non-numeric height", "type octile\nheight two\nwidth 3\nmap\n", "line 2: height is not an integer: 'two'"},
      {"missing map line", "type octile\nheight 2\nwidth 3\n...\n...\n", "line 4: expected 'map'"},
      {"truncated", h + "...\n", "file ends after 1 of 2 rows"},
      {"header only", h, "file ends after 0 of 2 rows"},
      {"short row", h + "...\n..\n", "line 6: expected 3 cells, got 2"},
      {"long row", h + "....\n...\n", "line 5: expected 3 cells, got 4"},
      {"bad character", h + "...\n.#.\n", "line 6: unexpected character '#' at column 2"},
      {"control character", h + "..\t\n...\n", "line 5: unexpected character '\\x09' at column 3"},
      {"stray CR", h + "...\r\r\n...\n", "line 5: expected 3 cells, got 4"},
      {"extra row", h + "...\n...\n...\n", "line 7: unexpected text after the last of 2 rows"},
      {"text after blank lines", h + "...\n...\n\n\nx\n", "line 9: unexpected text"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const auto r = maps::parse_movingai_map(c[1]);
    CHECK_FALSE(r);
    CHECK_THAT(r.error, Catch::Matchers::Contains(c[2]));
  }
}

TEST_CASE("malformed scenarios give an error naming the line", "[movingai][scen][errors]") {
  const std::string v = "version 1\n";
  const std::string cases[][3] = {
      {"empty file", "", "missing 'version' line"},
      {"blank file", "\n \n\t\n", "missing 'version' line"},
      {"no version line", "0\ta.map\t4\t4\t0\t0\t1\t1\t1\n", "line 1: expected 'version X[.Y]'"},
      {"bad version", "version one\n", "line 1: expected 'version X[.Y]'"},
      {"version without number", "version\n", "line 1: expected 'version X[.Y]'"},
      {"missing fields", v + "0\ta.map\t4\t4\t0\t0\t1\t1\n", "line 2: expected 9 fields"},
      {"extra field", v + "0\ta.map\t4\t4\t0\t0\t1\t1\t1\t9\n", "got 10"},
      {"map name with a space", v + "0 my map.map 4 4 0 0 1 1 1\n", "line 2: expected 9 fields"},
      {"non-numeric bucket", v + "b\ta.map\t4\t4\t0\t0\t1\t1\t1\n", "line 2: bucket is not an integer: 'b'"},
      {"partly numeric", v + "0\ta.map\t4\t4\t0\t0\t1x\t1\t1\n", "line 2: goal x is not an integer: '1x'"},
      {"float coordinate", v + "0\ta.map\t4\t4\t0\t0.5\t1\t1\t1\n", "start y is not an integer"},
      {"huge coordinate", v + "0\ta.map\t4\t4\t0\t0\t4000000000\t1\t1\n", "goal x is out of range: '4000000000'"},
      {"zero map width", v + "0\ta.map\t0\t4\t0\t0\t1\t1\t1\n", "line 2: map width must be 1..65535, got '0'"},
      {"huge map height", v + "0\ta.map\t4\t70000\t0\t0\t1\t1\t1\n", "map height must be 1..65535"},
      {"start outside", v + "\n0\ta.map\t4\t4\t4\t0\t1\t1\t1\n", "line 3: start (4, 0) is outside the 4x4 map"},
      {"negative goal", v + "0\ta.map\t4\t4\t0\t0\t1\t-1\t1\n", "goal (1, -1) is outside the 4x4 map"},
      {"non-numeric optimal", v + "0\ta.map\t4\t4\t0\t0\t1\t1\tabc\n", "optimal length is not a number: 'abc'"},
      {"trailing junk", v + "0\ta.map\t4\t4\t0\t0\t1\t1\t1.5x\n", "optimal length is not a number"},
      {"negative optimal", v + "0\ta.map\t4\t4\t0\t0\t1\t1\t-1.5\n", "optimal length must be finite and >= 0"},
      {"nan optimal", v + "0\ta.map\t4\t4\t0\t0\t1\t1\tnan\n", "must be finite"},
      {"infinite optimal", v + "0\ta.map\t4\t4\t0\t0\t1\t1\tinf\n", "must be finite"},
      {"overflowing optimal", v + "0\ta.map\t4\t4\t0\t0\t1\t1\t1e999\n", "must be finite"},
      {"bad later line", v + "0\ta.map\t4\t4\t0\t0\t1\t1\t1\r\n0\ta.map\t4\t4\t0\t0\t1\t1\n", "line 3: expected 9"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const auto r = maps::parse_movingai_scen(c[1]);
    CHECK_FALSE(r);
    CHECK_THAT(r.error, Catch::Matchers::Contains(c[2]));
  }
}

TEST_CASE("NUL bytes and binary junk are errors, not crashes", "[movingai][errors]") {
  constexpr char with_nul[] = "type octile\nheight 1\nwidth 2\nmap\n.\0\n";
  const std::string junk(with_nul, sizeof with_nul - 1);
  const auto r = maps::parse_movingai_map(junk);
  CHECK_THAT(r.error, Catch::Matchers::Contains("line 5: unexpected character '\\x00' at column 2"));
  constexpr char binary[] = "\xff\xfe\x00\x01version 1";
  const std::string bytes(binary, sizeof binary - 1);
  CHECK_FALSE(maps::parse_movingai_scen(bytes));
}

TEST_CASE("loading files: errors carry the path", "[movingai][files]") {
  const auto missing = maps::load_movingai_map("/nonexistent/dir/nothing.map");
  CHECK_FALSE(missing);
  CHECK_THAT(missing.error, Catch::Matchers::StartsWith("/nonexistent/dir/nothing.map: cannot open file"));
  const auto missing_scen = maps::load_movingai_scen("/nonexistent/dir/nothing.map.scen");
  CHECK_THAT(missing_scen.error, Catch::Matchers::StartsWith("/nonexistent/dir/nothing.map.scen: cannot open file"));

  const auto dir = maps::load_movingai_map(std::filesystem::temp_directory_path().string());
  CHECK_FALSE(dir);
  CHECK_THAT(dir.error, Catch::Matchers::Contains("cannot read file"));

  const TempFile bad("bad_row.map", std::string{header_3x2} + "...\n..\n");
  const auto r = maps::load_movingai_map(bad.path.string());
  CHECK(r.error == bad.path.string() + ": line 6: expected 3 cells, got 2");
  const TempFile cut("cut.map", std::string{header_3x2} + "...\n");
  CHECK(maps::load_movingai_map(cut.path.string()).error == cut.path.string() + ": file ends after 1 of 2 rows");

  const TempFile good("good.map", tiny_map);
  const auto ok = maps::load_movingai_map(good.path.string());
  CHECK(ok.error == "");
  CHECK(ok);
  const TempFile scen("outside.scen", "version 1\n0\ta.map\t4\t4\t9\t0\t1\t1\t1\n");
  CHECK(maps::load_movingai_scen(scen.path.string()).error ==
        scen.path.string() + ": line 2: start (9, 0) is outside the 4x4 map");
}

TEST_CASE("copy_to_grid resizes and copies, or refuses a map that does not fit", "[movingai][grid]") {
  const auto r = maps::parse_movingai_map(tiny_map);
  REQUIRE(r);
  const maps::GridMap& m = *r.value;

  core::Grid<8, 8> grid;
  REQUIRE(maps::copy_to_grid(m, grid) == core::GridStatus::ok);
  CHECK(grid.width() == 4);
  CHECK(grid.height() == 3);
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 4; ++x) CHECK(grid.at({x, y}) == m.at(x, y));
  }

  core::Grid<4, 2> small;  // wide enough, too short
  REQUIRE(small.resize(2, 2) == core::GridStatus::ok);
  CHECK(maps::copy_to_grid(m, small) == core::GridStatus::too_large);
  CHECK(small.width() == 2);  // unchanged
  CHECK(small.height() == 2);
  core::Grid<3, 8> narrow;
  CHECK(maps::copy_to_grid(m, narrow) == core::GridStatus::too_large);

  CHECK(maps::copy_to_grid(maps::GridMap{}, grid) == core::GridStatus::empty);
  maps::GridMap inconsistent{2, 2, {core::cost::free_space}};
  CHECK(maps::copy_to_grid(inconsistent, grid) == core::GridStatus::empty);
  CHECK(grid.width() == 4);  // unchanged by the refusals
  CHECK(inconsistent.at(1, 1) == core::cost::lethal);
}

TEST_CASE("a shared map into a Grid: fits 64x64, too large for 32x32", "[movingai][grid][shared]") {
  const auto arena = maps::load_movingai_map(std::string{FASTNAV_SHARED_DIR} + "/movingai/arena.map");
  REQUIRE(arena);
  static core::Grid<64, 64> fits;
  static core::Grid<32, 32> small;
  CHECK(maps::copy_to_grid(*arena.value, fits) == core::GridStatus::ok);
  CHECK(fits.width() == 49);
  CHECK(maps::copy_to_grid(*arena.value, small) == core::GridStatus::too_large);
  CHECK(small.width() == 0);
}
