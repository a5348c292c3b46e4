#include "file_bytes.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>

namespace fastnav::maps::detail {
namespace {
struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
}  // namespace

bool read_file_head(const std::string& path, std::string& head, std::string& error) {
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot open file: " + std::generic_category().message(errno);
    return false;
  }
  std::array<char, 64> buf{};
  const std::size_t n = std::fread(buf.data(), 1, buf.size(), f.get());
  if (std::ferror(f.get()) != 0) {
    error = "cannot read file: " + std::generic_category().message(errno);
    return false;
  }
  head.assign(buf.data(), n);
  return true;
}

std::string_view first_token(std::string_view s) noexcept {
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  const std::size_t start = s.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return {};
  s.remove_prefix(start);
  return s.substr(0, s.find_first_of(" \t\r\n"));
}

bool read_file_bytes(const std::string& path, std::string& out, std::string& error, std::size_t limit) {
  out.clear();
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot open file: " + std::generic_category().message(errno);
    return false;
  }
  std::array<char, 1 << 16> buf{};
  for (;;) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f.get());
    out.append(buf.data(), n);
    if (out.size() > limit) {
      error = "file is larger than " + std::to_string(limit) + " bytes";
      return false;
    }
    if (n < buf.size()) break;
  }
  if (std::ferror(f.get()) != 0) {
    // EISDIR for a directory: fopen succeeds on Linux, the first read fails.
    error = "cannot read file: " + std::generic_category().message(errno);
    return false;
  }
  return true;
}

std::string quote(std::string_view s) {
  constexpr std::size_t limit = 40;
  std::string out = "'";
  for (const char c : s.substr(0, limit)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      constexpr const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4U];
      out += hex[u & 15U];
    }
  }
  if (s.size() > limit) out += "...";
  out += "'";
  return out;
}

std::string at_line(std::size_t line, const std::string& message) { return "line " + std::to_string(line) + ": " + message; }

}  // namespace fastnav::maps::detail
