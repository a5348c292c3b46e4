#include "text_numbers.hpp"

#include <limits>

namespace fastnav::cli {
namespace {

/// "'TEXT'" and then `rest` (appended, not concatenated: GCC 12's -Wrestrict misreads the latter).
std::string quoted(std::string_view text, std::string_view rest) {
  std::string s;
  s.reserve(text.size() + rest.size() + 2);
  s.append(1, '\'').append(text).append(1, '\'').append(rest);
  return s;
}

}  // namespace

bool parse_size(std::string_view text, int& width, int& height) {
  std::array<int, 2> wh{};
  if (!parse_fields(text, 'x', wh) || wh[0] <= 0 || wh[1] <= 0) return false;
  width = wh[0];
  height = wh[1];
  return true;
}

std::string parse_range(std::string_view text, std::uint64_t max_span, std::uint64_t& first, std::uint64_t& last) {
  const std::size_t dots = text.find("..");
  if (dots == std::string_view::npos) return "no '..'";
  std::uint64_t a = 0, b = 0;
  for (const auto& [part, value] : {std::pair{text.substr(0, dots), &a}, std::pair{text.substr(dots + 2), &b}}) {
    const std::errc ec = read_number(part, *value);
    if (ec == std::errc::result_out_of_range)
      return quoted(part, " is larger than " + std::to_string(std::numeric_limits<std::uint64_t>::max()));
    if (ec != std::errc{}) return part.empty() ? "a number is missing" : quoted(part, " is not a whole number");
  }
  if (a > b) return std::to_string(a) + " is greater than " + std::to_string(b);
  if (b - a > max_span) return "it spans more than " + std::to_string(max_span + 1) + " numbers";
  first = a;
  last = b;
  return {};
}

}  // namespace fastnav::cli
