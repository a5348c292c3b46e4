#pragma once
// Line and field splitting for the text map formats (Moving AI, ARIA). Views only: nothing is
// copied or allocated. Internal to app/maps.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <string_view>
#include <system_error>

namespace fastnav::maps::detail {

// Yields the lines of a text, each without its '\n' and one trailing '\r' (CRLF files).
class Lines {
 public:
  explicit Lines(std::string_view text) noexcept : text_(text) {}
  bool next(std::string_view& line) noexcept {
    if (pos_ >= text_.size()) return false;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number_;
    return true;
  }
  /// 1-based number of the line last returned.
  std::size_t number() const noexcept { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

constexpr bool is_blank(char c) noexcept { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline bool is_blank_line(std::string_view line) noexcept { return std::all_of(line.begin(), line.end(), is_blank); }

// Whitespace-separated fields; keeps the first N, counts all.
template <std::size_t N>
struct Fields {
  std::array<std::string_view, N> f{};
  std::size_t count = 0;
};

template <std::size_t N>
Fields<N> split(std::string_view line) noexcept {
  Fields<N> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (out.count < N) out.f[out.count] = line.substr(start, i - start);
    ++out.count;
  }
  return out;
}

template <class T>
bool parse_int(std::string_view s, T& out) noexcept {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc{} && p == end;
}

}  // namespace fastnav::maps::detail
