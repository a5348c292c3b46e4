// ARIA "2D-Map" text: header keywords, then LINES and DATA sections, rasterised into a grid.
// Everything is read and checked first (counts, bounds, grid size), then the grid is made, so
// a lying header costs no memory and a bad file leaves nothing half-built.
#include "fastnav/maps/aria_map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <system_error>
#include <vector>

#include "file_bytes.hpp"
#include "supercover.hpp"
#include "text_lines.hpp"

namespace fastnav::maps {
namespace {

using detail::at_line;
using detail::quote;

constexpr double default_resolution_m = 0.1;
// ARIA writes int coordinates; anything wider is not a map.
constexpr std::int64_t max_coordinate = std::int64_t{1} << 31;

struct XY {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

struct Segment {
  XY a;
  XY b;
};

struct Bounds {
  XY min;
  XY max;
  void widen(XY p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  bool holds(XY p) const { return p.x >= min.x && p.y >= min.y && p.x <= max.x && p.y <= max.y; }
};

// A header value and the line it was on (0: not given).
template <class T>
struct Given {
  std::optional<T> value;
  std::size_t line = 0;
};

struct Header {
  Given<XY> min_pos, max_pos, line_min_pos, line_max_pos;
  Given<std::int64_t> num_points, num_lines;
  std::vector<MapPoint> points;  // the Cairn goals, docks and homes, in file order
};

struct Parsed {
  Header header;
  std::vector<XY> points;
  std::vector<std::size_t> point_lines;  // file line of each point, for errors
  std::vector<Segment> segments;
  std::vector<std::size_t> segment_lines;
};

// Thrown inside the parser, caught at its boundary: "line N: message".
struct Invalid {
  std::string message;
};

[[noreturn]] void invalid(std::size_t line, const std::string& message) { throw Invalid{at_line(line, message)}; }

std::int64_t coordinate(std::string_view s, std::size_t line, const char* what) {
  std::int64_t v = 0;
  if (!detail::parse_int(s, v)) invalid(line, std::string{what} + " is not an integer (millimetres): " + quote(s));
  if (v < -max_coordinate || v > max_coordinate) invalid(line, std::string{what} + " is out of range: " + quote(s));
  return v;
}

std::int64_t count(std::string_view s, std::size_t line, std::string_view keyword) {
  std::int64_t v = 0;
  if (!detail::parse_int(s, v) || v < 0) invalid(line, std::string{keyword} + " must be a count >= 0, got " + quote(s));
  return v;
}

// The fields of a Cairn line after "Cairn:": bare words, and quoted strings that may hold
// blanks and the escapes \" and \\ (ARIA writes a name as one quoted argument).
std::vector<std::string> cairn_fields(std::string_view s, std::size_t line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  for (;;) {
    while (i < s.size() && detail::is_blank(s[i])) ++i;
    if (i == s.size()) break;
    std::string field;
    if (s[i] == '"') {
      ++i;
      bool closed = false;
      while (i < s.size()) {
        const char c = s[i++];
        if (c == '"') {
          closed = true;
          break;
        }
        if (c == '\\' && i < s.size() && (s[i] == '"' || s[i] == '\\')) {
          field += s[i++];
          continue;
        }
        field += c;
      }
      if (!closed) invalid(line, "Cairn: a quoted field has no closing quote");
      if (i < s.size() && !detail::is_blank(s[i])) invalid(line, "Cairn: expected a blank after a closing quote");
    } else {
      while (i < s.size() && !detail::is_blank(s[i])) field += s[i++];
    }
    out.push_back(std::move(field));
  }
  return out;
}

double cairn_number(const std::string& s, std::size_t line, const std::string& what, double limit) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc{} || p != end || !std::isfinite(v)) invalid(line, what + " is not a number: " + quote(s));
  if (std::fabs(v) > limit) invalid(line, what + " is out of range: " + quote(s));
  return v;
}

// "Cairn: TYPE X Y TH "description" ICON "name" ...": goals, docks and homes are kept (X, Y in
// millimetres, TH in degrees); every other type (ForbiddenLine, ...) is read past.
void cairn_line(std::string_view rest, std::size_t line, std::vector<MapPoint>& points) {
  while (!rest.empty() && detail::is_blank(rest.front())) rest.remove_prefix(1);
  const std::string_view type = detail::split<1>(rest).f[0];
  std::optional<PointKind> kind;
  if (type == "Goal" || type == "GoalWithHeading") {
    kind = PointKind::goal;
  } else if (type.substr(0, 4) == "Dock") {
    kind = PointKind::dock;
  } else if (type == "RobotHome" || type == "Home") {
    kind = PointKind::home;
  }
  if (!kind) return;
  const std::vector<std::string> f = cairn_fields(rest, line);
  const std::string what = "Cairn: " + std::string{type};
  if (f.size() < 4) invalid(line, what + " expects X Y TH \"\" ICON \"name\", got " + quote(rest));
  MapPoint p;
  p.kind = *kind;
  p.type = f[0];
  const auto limit = static_cast<double>(max_coordinate);
  p.position.x = cairn_number(f[1], line, what + " x", limit) / 1000.0;
  p.position.y = cairn_number(f[2], line, what + " y", limit) / 1000.0;
  p.heading_deg = cairn_number(f[3], line, what + " heading", 1e6);
  if (f.size() >= 7) p.name = f[6];
  points.push_back(std::move(p));
}

// "Keyword: a b" with exactly `n` fields after the keyword.
template <std::size_t N>
detail::Fields<N + 2> fields_of(std::string_view line, std::size_t number, std::string_view keyword, std::size_t n) {
  const auto f = detail::split<N + 2>(line);
  if (f.count != n + 1) {
    invalid(number, std::string{keyword} + " expects " + std::to_string(n) + (n == 1 ? " value" : " values") + ", got " +
                        std::to_string(f.count - 1));
  }
  return f;
}

void header_line(std::string_view line, std::size_t number, Header& h) {
  const auto first = detail::split<1>(line).f[0];
  if (first.size() < 2 || first.back() != ':') invalid(number, "expected 'Keyword: ...', LINES or DATA, got " + quote(line));
  const std::string_view keyword = first.substr(0, first.size() - 1);
  const auto set_xy = [&](Given<XY>& slot) {
    if (slot.value) invalid(number, "duplicate " + std::string{keyword} + " (first on line " + std::to_string(slot.line) + ")");
    const auto f = fields_of<2>(line, number, first, 2);
    slot.value = XY{coordinate(f.f[1], number, "x"), coordinate(f.f[2], number, "y")};
    slot.line = number;
  };
  const auto set_count = [&](Given<std::int64_t>& slot) {
    if (slot.value) invalid(number, "duplicate " + std::string{keyword} + " (first on line " + std::to_string(slot.line) + ")");
    const auto f = fields_of<1>(line, number, first, 1);
    slot.value = count(f.f[1], number, keyword);
    slot.line = number;
  };
  if (keyword == "MinPos") {
    set_xy(h.min_pos);
  } else if (keyword == "MaxPos") {
    set_xy(h.max_pos);
  } else if (keyword == "LineMinPos") {
    set_xy(h.line_min_pos);
  } else if (keyword == "LineMaxPos") {
    set_xy(h.line_max_pos);
  } else if (keyword == "NumPoints") {
    set_count(h.num_points);
  } else if (keyword == "NumLines") {
    set_count(h.num_lines);
  } else if (keyword == "Cairn") {
    cairn_line(line.substr(static_cast<std::size_t>(first.data() + first.size() - line.data())), number, h.points);
  } else if (keyword == "Resolution") {
    const auto f = fields_of<1>(line, number, first, 1);
    std::int64_t mm = 0;
    if (!detail::parse_int(f.f[1], mm) || mm <= 0)
      invalid(number, "Resolution must be a positive integer (mm), got " + quote(f.f[1]));
  }
  // Every other keyword (Cairn:, CairnInfo:, MapInfo:, ObjectInfo:, PointsAreSorted:, ...)
  // describes things fastnav does not use.
}

enum class Section : std::uint8_t { header, lines, data };

Parsed parse_text(std::string_view text) {
  detail::Lines lines(text);
  std::string_view line;
  if (!lines.next(line)) invalid(1, "file is empty: expected '2D-Map'");
  const auto magic = detail::split<2>(line);
  if (magic.count != 1 || magic.f[0].substr(0, 6) != "2D-Map") invalid(1, "expected '2D-Map', got " + quote(line));

  Parsed p;
  Section section = Section::header;
  bool seen_lines = false;
  bool seen_data = false;
  while (lines.next(line)) {
    const std::size_t n = lines.number();
    if (detail::is_blank_line(line)) continue;
    const auto f = detail::split<5>(line);
    if (f.count == 1 && (f.f[0] == "LINES" || f.f[0] == "DATA")) {
      const bool is_lines = f.f[0] == "LINES";
      bool& seen = is_lines ? seen_lines : seen_data;
      if (seen) invalid(n, "second " + std::string{f.f[0]} + " section");
      seen = true;
      section = is_lines ? Section::lines : Section::data;
      continue;
    }
    switch (section) {
      case Section::header:
        header_line(line, n, p.header);
        break;
      case Section::lines:
        if (f.count != 4) invalid(n, "expected a line 'x1 y1 x2 y2' (mm), got " + std::to_string(f.count) + " fields");
        p.segments.push_back({{coordinate(f.f[0], n, "x1"), coordinate(f.f[1], n, "y1")},
                              {coordinate(f.f[2], n, "x2"), coordinate(f.f[3], n, "y2")}});
        p.segment_lines.push_back(n);
        break;
      case Section::data:
        if (f.count != 2) invalid(n, "expected a point 'x y' (mm), got " + std::to_string(f.count) + " fields");
        p.points.push_back({coordinate(f.f[0], n, "x"), coordinate(f.f[1], n, "y")});
        p.point_lines.push_back(n);
        break;
    }
  }
  const Header& h = p.header;
  if (h.num_points.value && static_cast<std::size_t>(*h.num_points.value) != p.points.size()) {
    invalid(h.num_points.line, "NumPoints is " + std::to_string(*h.num_points.value) + " but DATA has " +
                                   std::to_string(p.points.size()) + " points");
  }
  if (h.num_lines.value && static_cast<std::size_t>(*h.num_lines.value) != p.segments.size()) {
    invalid(h.num_lines.line, "NumLines is " + std::to_string(*h.num_lines.value) + " but LINES has " +
                                  std::to_string(p.segments.size()) + " lines");
  }
  return p;
}

// The grid's extent: the declared bounds (points', then lines'), else the data's own.
Bounds extent(const Parsed& p) {
  const Header& h = p.header;
  const auto pair_up = [](const Given<XY>& lo, const Given<XY>& hi, const char* what) {
    if (lo.value.has_value() != hi.value.has_value())
      invalid(std::max(lo.line, hi.line), std::string{what} + " must be given together");
  };
  pair_up(h.min_pos, h.max_pos, "MinPos and MaxPos");
  pair_up(h.line_min_pos, h.line_max_pos, "LineMinPos and LineMaxPos");
  std::optional<Bounds> b;
  const auto add = [&](const Given<XY>& lo_given, const Given<XY>& hi_given, const char* what) {
    const XY lo = *lo_given.value;
    const XY hi = *hi_given.value;
    if (lo.x > hi.x || lo.y > hi.y) invalid(hi_given.line, std::string{what} + ": the minimum is above the maximum");
    if (!b) {
      b = Bounds{lo, hi};
    } else {
      b->widen(lo);
      b->widen(hi);
    }
  };
  if (h.min_pos.value) add(h.min_pos, h.max_pos, "MinPos / MaxPos");
  if (h.line_min_pos.value) add(h.line_min_pos, h.line_max_pos, "LineMinPos / LineMaxPos");
  if (b) {
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      if (!b->holds(p.points[i])) {
        invalid(p.point_lines[i], "point (" + std::to_string(p.points[i].x) + ", " + std::to_string(p.points[i].y) +
                                      ") is outside the map's MinPos / MaxPos");
      }
    }
    for (std::size_t i = 0; i < p.segments.size(); ++i) {
      if (!b->holds(p.segments[i].a) || !b->holds(p.segments[i].b)) {
        invalid(p.segment_lines[i], "line end outside the map's MinPos / MaxPos (and LineMinPos / LineMaxPos)");
      }
    }
    return *b;
  }
  if (p.points.empty() && p.segments.empty()) invalid(1, "no MinPos / MaxPos and no points or lines: the map has no extent");
  Bounds d{p.points.empty() ? p.segments.front().a : p.points.front(),
           p.points.empty() ? p.segments.front().a : p.points.front()};
  for (const XY& q : p.points) d.widen(q);
  for (const Segment& s : p.segments) {
    d.widen(s.a);
    d.widen(s.b);
  }
  return d;
}

hal::Result<LoadedMap> build(std::string_view text, const LoadOptions& options) {
  const double resolution_m = options.resolution_m == 0.0 ? default_resolution_m : options.resolution_m;
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    return detail::fail<LoadedMap>("resolution must be finite and > 0, got " + std::to_string(resolution_m));
  }
  Parsed p = parse_text(text);
  const Bounds b = extent(p);

  const double cell_mm = resolution_m * 1000.0;
  const double span_x = std::floor(static_cast<double>(b.max.x - b.min.x) / cell_mm) + 1.0;
  const double span_y = std::floor(static_cast<double>(b.max.y - b.min.y) / cell_mm) + 1.0;
  const auto limit = static_cast<double>(options.max_cells);
  constexpr auto max_side = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  if (!(span_x * span_y <= limit) || span_x > max_side || span_y > max_side) {
    return detail::fail<LoadedMap>("the map's extent, " + std::to_string(b.max.x - b.min.x) + " x " +
                                   std::to_string(b.max.y - b.min.y) + " mm at " + std::to_string(resolution_m) +
                                   " m a cell, needs more than the limit of " + std::to_string(options.max_cells) +
                                   " cells: use a coarser resolution");
  }
  LoadedMap m;
  m.format = MapFormat::aria;
  m.frame.resolution_m = resolution_m;
  m.frame.origin_x_m = static_cast<double>(b.min.x) / 1000.0;
  m.frame.origin_y_m = static_cast<double>(b.min.y) / 1000.0;
  m.points = std::move(p.header.points);
  GridMap& g = m.grid;
  g.width = static_cast<std::int32_t>(span_x);
  g.height = static_cast<std::int32_t>(span_y);
  g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), core::cost::free_space);

  // (i, j): column and row counted from the bottom, as ARIA's y is up.
  const auto mark = [&g](std::int64_t i, std::int64_t j) {
    if (i < 0 || j < 0 || i >= g.width || j >= g.height) return;
    const auto row = static_cast<std::size_t>(g.height - 1 - j);
    g.cells[row * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(i)] = core::cost::lethal;
  };
  const auto cell_x = [&](std::int64_t x) { return static_cast<double>(x - b.min.x) / cell_mm; };
  const auto cell_y = [&](std::int64_t y) { return static_cast<double>(y - b.min.y) / cell_mm; };
  for (const Segment& s : p.segments) detail::supercover_line(cell_x(s.a.x), cell_y(s.a.y), cell_x(s.b.x), cell_y(s.b.y), mark);
  for (const XY& q : p.points) {
    mark(static_cast<std::int64_t>(std::floor(cell_x(q.x))), static_cast<std::int64_t>(std::floor(cell_y(q.y))));
  }
  return detail::success(std::move(m));
}

hal::Result<LoadedMap> parse(std::string_view text, const LoadOptions& options) {
  try {
    return build(text, options);
  } catch (const Invalid& e) {
    return detail::fail<LoadedMap>(e.message);
  }
}

}  // namespace

hal::Result<LoadedMap> parse_aria_map(std::string_view text, const LoadOptions& options) noexcept {
  return detail::guard<LoadedMap>([&] { return parse(text, options); });
}

hal::Result<LoadedMap> load_aria_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] {
    std::string text;
    std::string error;
    if (!detail::read_file_bytes(path, text, error)) return detail::fail<LoadedMap>(path + ": " + error);
    return detail::with_path(path, parse(text, options));
  });
}

}  // namespace fastnav::maps
