// The error texts' builder: what fits is kept, the rest cut, always NUL-terminated.
#include <catch2/catch.hpp>

#include <array>
#include <string>

#include "fixed_text.hpp"

using fastnav::pioneer::FixedText;

TEST_CASE("fixed text: text and decimal numbers, as snprintf would print them") {
  std::array<char, 64> buffer{};
  FixedText(buffer) << "line " << std::uint32_t{0} << ", " << std::uint32_t{4294967295U} << ": " << "bad value";
  CHECK(std::string(buffer.data()) == "line 0, 4294967295: bad value");
}

TEST_CASE("fixed text: what does not fit is cut, and the text stays terminated") {
  std::array<char, 8> buffer{};
  buffer.fill('x');
  FixedText t(buffer);
  t << "abcdef" << std::uint32_t{12345};
  CHECK(std::string(t.c_str()) == "abcdef1");
  CHECK(buffer[7] == '\0');
  std::array<char, 1> one{{'x'}};
  FixedText(one) << "anything";
  CHECK(one[0] == '\0');
}
