#pragma once
// The tool's one parser of numbers in text it splits itself: `sim --seeds A..B`, `--figure-size
// WxH`, `plan --start X,Y`, `run --start X,Y,DEG` and `--goal X,Y` (options CLI11 converts
// whole are checked with option_checks.hpp's validators). std::from_chars underneath: no locale,
// no errno, the whole field or nothing. A field may start with white space and a '+', as
// strtod and strtoull read it (what the sscanf parsing these replaced accepted).
#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace fastnav::cli {

/// Reads all of `text` as one number into `v`: std::errc{} on success, else invalid_argument
/// (not a number of T, or more after it) or result_out_of_range (too large for T); `v` is
/// untouched on failure. O(text).
template <class T>
std::errc read_number(std::string_view text, T& v) {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || (text[i] >= '\t' && text[i] <= '\r'))) ++i;
  if (i + 1 < text.size() && text[i] == '+' && text[i + 1] != '-' && text[i + 1] != '+') ++i;
  const char* first = text.data() + i;
  const char* last = text.data() + text.size();
  if (first == last) return std::errc::invalid_argument;
  T value{};
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc{}) return ec;
  if (end != last) return std::errc::invalid_argument;
  v = value;
  return {};
}

/// read_number's verdict as a bool.
template <class T>
bool parse_number(std::string_view text, T& v) {
  return read_number(text, v) == std::errc{};
}

/// Exactly N numbers separated by `separator` ("1.5,2,90" with N = 3); all or nothing. O(text).
template <class T, std::size_t N>
bool parse_fields(std::string_view text, char separator, std::array<T, N>& out) {
  std::array<T, N> values{};
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t cut = k + 1 < N ? text.find(separator) : std::string_view::npos;
    if (k + 1 < N && cut == std::string_view::npos) return false;
    if (!parse_number(text.substr(0, cut), values[k])) return false;
    text = cut == std::string_view::npos ? std::string_view{} : text.substr(cut + 1);
  }
  out = values;
  return true;
}

/// "WxH": two sizes greater than zero. False (and `width`, `height` untouched) otherwise. O(text).
bool parse_size(std::string_view text, int& width, int& height);

/// "A..B": two whole numbers with A <= B and B - A <= `max_span`. Empty on success, else why not
/// (to follow the option's own message). O(text).
std::string parse_range(std::string_view text, std::uint64_t max_span, std::uint64_t& first, std::uint64_t& last);

}  // namespace fastnav::cli
