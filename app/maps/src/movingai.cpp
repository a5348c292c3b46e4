// Moving AI .map / .scen parsing. The parsers only look inside the text they are given and
// allocate at most in proportion to its size, so a lying header cannot cost memory.
#include "fastnav/maps/movingai.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "file_bytes.hpp"
#include "text_lines.hpp"

namespace fastnav::maps {
namespace {

using detail::is_blank_line;
using detail::Lines;
using detail::parse_int;
using detail::split;

constexpr std::int64_t max_side = 65535;
constexpr std::int64_t max_cells = std::int64_t{1} << 26;

// A field echoed in an error: quoted, cut short so a huge token cannot make a huge message.
std::string quote(std::string_view s) {
  constexpr std::size_t limit = 40;
  std::string out = "'";
  out.append(s.substr(0, limit));
  if (s.size() > limit) out += "...";
  out += "'";
  return out;
}

std::string describe_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string{'\'', c, '\''};
  constexpr const char* hex = "0123456789abcdef";
  return std::string{"'\\x"} + hex[u >> 4U] + hex[u & 15U] + "'";
}

std::string at_line(std::size_t line, const std::string& message) {
  return "line " + std::to_string(line) + ": " + message;
}

template <class T>
hal::Result<T> fail(std::string message) {
  hal::Result<T> r;
  r.error = std::move(message);
  return r;
}

// Parses a side length (map or scenario header) into 1..max_side.
bool parse_side(std::string_view s, std::int32_t& out, const char* what, std::string& error) {
  std::int64_t v = 0;
  const bool integral = parse_int(s, v);
  if (!integral && s.find_first_not_of("-0123456789") != std::string_view::npos) {
    error = std::string{what} + " is not an integer: " + quote(s);
    return false;
  }
  if (!integral || v < 1 || v > max_side) {
    error = std::string{what} + " must be 1.." + std::to_string(max_side) + ", got " + quote(s);
    return false;
  }
  out = static_cast<std::int32_t>(v);
  return true;
}

// Cost of a map character, or false if it is none of the Moving AI terrain characters.
bool terrain(char c, core::Cost& out) noexcept {
  switch (c) {
    case '.':
    case 'G':
    case 'S': out = core::cost::free_space; return true;
    case '@':
    case 'O':
    case 'T':
    case 'W': out = core::cost::lethal; return true;
    default: return false;
  }
}

hal::Result<GridMap> parse_map(std::string_view text) {
  Lines lines(text);
  std::string_view line;

  if (!lines.next(line)) return fail<GridMap>("file is empty: expected 'type octile'");
  const auto type = split<3>(line);
  if (type.count != 2 || type.f[0] != "type" || type.f[1] != "octile") {
    return fail<GridMap>(at_line(1, "expected 'type octile'"));
  }

  // height and width, in either order.
  std::int32_t height = 0;
  std::int32_t width = 0;
  for (int i = 0; i < 2; ++i) {
    if (!lines.next(line)) {
      return fail<GridMap>(at_line(lines.number() + 1, "file ends in the header: expected 'height H' and 'width W'"));
    }
    const auto kv = split<3>(line);
    const bool is_h = kv.count == 2 && kv.f[0] == "height";
    const bool is_w = kv.count == 2 && kv.f[0] == "width";
    if (!is_h && !is_w) return fail<GridMap>(at_line(lines.number(), "expected 'height H' or 'width W'"));
    std::int32_t& side = is_h ? height : width;
    if (side != 0) return fail<GridMap>(at_line(lines.number(), "duplicate '" + std::string{kv.f[0]} + "'"));
    std::string error;
    if (!parse_side(kv.f[1], side, is_h ? "height" : "width", error)) return fail<GridMap>(at_line(lines.number(), error));
  }
  const std::int64_t cells = std::int64_t{width} * height;
  if (cells > max_cells) {
    return fail<GridMap>(at_line(lines.number(), "map of " + std::to_string(width) + "x" + std::to_string(height) +
                                                     " cells exceeds the limit of " + std::to_string(max_cells) + " cells"));
  }

  if (!lines.next(line)) return fail<GridMap>(at_line(lines.number() + 1, "file ends in the header: expected 'map'"));
  const auto map = split<2>(line);
  if (map.count != 1 || map.f[0] != "map") return fail<GridMap>(at_line(lines.number(), "expected 'map'"));

  GridMap m;
  m.width = width;
  m.height = height;
  // Each cell needs a byte of text, so this bounds the allocation by the input size.
  m.cells.reserve(std::min(static_cast<std::size_t>(cells), text.size()));
  const auto w = static_cast<std::size_t>(width);
  for (std::int32_t y = 0; y < height; ++y) {
    if (!lines.next(line)) {
      return fail<GridMap>("file ends after " + std::to_string(y) + " of " + std::to_string(height) + " rows");
    }
    if (line.size() != w) {
      return fail<GridMap>(at_line(lines.number(), "expected " + std::to_string(w) + " cells, got " + std::to_string(line.size())));
    }
    for (std::size_t x = 0; x < w; ++x) {
      core::Cost c = core::cost::lethal;
      if (!terrain(line[x], c)) {
        return fail<GridMap>(at_line(lines.number(), "unexpected character " + describe_char(line[x]) + " at column " +
                                                         std::to_string(x + 1)));
      }
      m.cells.push_back(c);
    }
  }
  while (lines.next(line)) {
    if (!line.empty()) {
      return fail<GridMap>(at_line(lines.number(), "unexpected text after the last of " + std::to_string(height) + " rows"));
    }
  }
  hal::Result<GridMap> r;
  r.value = std::move(m);
  return r;
}

// "X" or "X.Y" with non-negative integers.
bool parse_version(std::string_view s, int& major, int& minor) noexcept {
  const std::size_t dot = s.find('.');
  minor = 0;
  if (!parse_int(s.substr(0, dot), major) || major < 0) return false;
  if (dot == std::string_view::npos) return true;
  return parse_int(s.substr(dot + 1), minor) && minor >= 0;
}

bool parse_query(std::string_view line, ScenarioQuery& q, std::string& error) {
  const auto fields = split<9>(line);
  if (fields.count != 9) {
    error = "expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal y, optimal), got " +
            std::to_string(fields.count);
    return false;
  }
  const auto& f = fields.f;
  if (!parse_int(f[0], q.bucket)) {
    error = "bucket is not an integer: " + quote(f[0]);
    return false;
  }
  q.map_name = std::string{f[1]};
  if (!parse_side(f[2], q.map_width, "map width", error)) return false;
  if (!parse_side(f[3], q.map_height, "map height", error)) return false;

  const std::array<const char*, 4> names{"start x", "start y", "goal x", "goal y"};
  std::array<std::int32_t, 4> xy{};
  for (std::size_t i = 0; i < 4; ++i) {
    if (!parse_int(f[4 + i], xy[i])) {
      // Digits that do not fit are out of range, not "not an integer".
      const bool digits = f[4 + i].find_first_not_of("-0123456789") == std::string_view::npos;
      error = std::string{names[i]} + (digits ? " is out of range: " : " is not an integer: ") + quote(f[4 + i]);
      return false;
    }
  }
  q.start = {xy[0], xy[1]};
  q.goal = {xy[2], xy[3]};
  const core::GridView bounds{nullptr, q.map_width, q.map_height};
  for (const auto& [what, c] : {std::pair{"start", q.start}, std::pair{"goal", q.goal}}) {
    if (!bounds.contains(c)) {
      error = std::string{what} + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is outside the " +
              std::to_string(q.map_width) + "x" + std::to_string(q.map_height) + " map";
      return false;
    }
  }

  const std::string_view opt = f[8];
  const char* end = opt.data() + opt.size();
  const auto [p, ec] = std::from_chars(opt.data(), end, q.optimal);
  if (p != end || (ec != std::errc{} && ec != std::errc::result_out_of_range)) {
    error = "optimal length is not a number: " + quote(opt);
    return false;
  }
  if (ec != std::errc{} || !std::isfinite(q.optimal) || q.optimal < 0) {
    error = "optimal length must be finite and >= 0, got " + quote(opt);
    return false;
  }
  q.decimals = 0;
  const std::size_t dot = opt.find('.');
  if (dot != std::string_view::npos) {
    for (std::size_t i = dot + 1; i < opt.size() && opt[i] >= '0' && opt[i] <= '9' && q.decimals < 1000; ++i) ++q.decimals;
  }
  return true;
}

hal::Result<Scenario> parse_scen(std::string_view text) {
  Lines lines(text);
  std::string_view line;
  bool found = false;
  while (lines.next(line)) {
    if (!is_blank_line(line)) {
      found = true;
      break;
    }
  }
  if (!found) return fail<Scenario>("missing 'version' line: the file has no text");
  Scenario s;
  const auto v = split<3>(line);
  if (v.count != 2 || v.f[0] != "version" || !parse_version(v.f[1], s.version_major, s.version_minor)) {
    return fail<Scenario>(at_line(lines.number(), "expected 'version X[.Y]'"));
  }
  while (lines.next(line)) {
    if (is_blank_line(line)) continue;
    ScenarioQuery q;
    std::string error;
    if (!parse_query(line, q, error)) return fail<Scenario>(at_line(lines.number(), error));
    s.queries.push_back(std::move(q));
  }
  hal::Result<Scenario> r;
  r.value = std::move(s);
  return r;
}

std::string with_path(const std::string& path, const std::string& error) { return path + ": " + error; }

template <class T, class Parse>
hal::Result<T> load(const std::string& path, Parse parse) noexcept {
  try {
    std::string text;
    std::string error;
    if (!detail::read_file_bytes(path, text, error)) return fail<T>(with_path(path, error));
    hal::Result<T> r = parse(text);
    if (!r) r.error = with_path(path, r.error);
    return r;
  } catch (...) {  // only an allocation failure can get here
    hal::Result<T> r;
    try {
      r.error = path + ": out of memory";
    } catch (...) {
    }
    return r;
  }
}

template <class T, class Parse>
hal::Result<T> guarded(std::string_view text, Parse parse) noexcept {
  try {
    return parse(text);
  } catch (...) {  // only an allocation failure can get here
    hal::Result<T> r;
    try {
      r.error = "out of memory";
    } catch (...) {
    }
    return r;
  }
}

}  // namespace

core::Cost GridMap::at(std::int32_t x, std::int32_t y) const noexcept {
  if (x < 0 || y < 0 || x >= width || y >= height) return core::cost::lethal;
  const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  return i < cells.size() ? cells[i] : core::cost::lethal;
}

hal::Result<GridMap> parse_movingai_map(std::string_view text) noexcept { return guarded<GridMap>(text, parse_map); }
hal::Result<Scenario> parse_movingai_scen(std::string_view text) noexcept { return guarded<Scenario>(text, parse_scen); }
hal::Result<GridMap> load_movingai_map(const std::string& path) noexcept { return load<GridMap>(path, parse_map); }
hal::Result<Scenario> load_movingai_scen(const std::string& path) noexcept { return load<Scenario>(path, parse_scen); }

double scen_tolerance(const ScenarioQuery& q) noexcept {
  const double relative = std::isfinite(q.optimal) ? 1e-5 * std::fabs(q.optimal) : 0.0;
  // A whole number ("7") was printed with six significant digits, so it means 7.00000: only the
  // relative term applies. Otherwise the last printed decimal bounds the rounding.
  const double half_unit = q.decimals > 0 ? 0.5 * std::pow(10.0, -std::clamp(q.decimals, 1, 400)) : 0.0;
  return std::max(relative, half_unit) + 1e-9;
}

}  // namespace fastnav::maps
