#pragma once
// Builds a NUL-terminated message in a caller's fixed buffer, truncating what does not fit:
// the session's and the base's error texts, without snprintf (a bare-metal image links no C
// library for it: newlib's printf family may allocate). Private to the threadless client.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace fastnav::pioneer {

class FixedText {
 public:
  /// Starts an empty text in `buffer` (at least one byte). O(1), allocates nothing.
  explicit FixedText(std::span<char> buffer) noexcept : buffer_(buffer) { buffer_[0] = '\0'; }

  /// Appends as much of `text` as fits. O(text), allocates nothing.
  FixedText& operator<<(std::string_view text) noexcept {
    for (const char c : text) {
      if (size_ + 1 >= buffer_.size()) break;
      buffer_[size_++] = c;
    }
    buffer_[size_] = '\0';
    return *this;
  }
  /// Appends `value` in decimal. O(digits), allocates nothing.
  FixedText& operator<<(std::uint32_t value) noexcept {
    char digits[10];
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + value % 10U);
      value /= 10U;
    } while (value != 0);
    char reversed[10];
    for (std::size_t i = 0; i < n; ++i) reversed[i] = digits[n - 1 - i];
    return *this << std::string_view(reversed, n);
  }
  const char* c_str() const noexcept { return buffer_.data(); }

 private:
  std::span<char> buffer_;
  std::size_t size_ = 0;
};

}  // namespace fastnav::pioneer
