#pragma once
// Bounds-checked little-endian cursors over fixed buffers, private to the codec. A cursor
// that runs out of room or data sets `ok = false` and from then on reads zeros and writes
// nothing, so a decoder checks once at the end instead of after every field.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace fastnav::pioneer::detail {

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) noexcept : bytes_(bytes) {}

  std::size_t remaining() const noexcept { return ok_ ? bytes_.size() - pos_ : 0; }
  bool ok() const noexcept { return ok_; }

  std::uint8_t u8() noexcept {
    if (!take(1)) return 0;
    return bytes_[pos_ - 1];
  }
  std::uint16_t u16() noexcept {
    if (!take(2)) return 0;
    return static_cast<std::uint16_t>(bytes_[pos_ - 2] | (bytes_[pos_ - 1] << 8U));
  }
  std::int16_t s16() noexcept { return static_cast<std::int16_t>(u16()); }
  /// A NUL-terminated string; the view excludes the NUL and points into the buffer.
  std::string_view cstring() noexcept {
    if (!ok_) return {};
    for (std::size_t i = pos_; i < bytes_.size(); ++i) {
      if (bytes_[i] == 0) {
        const std::string_view s(reinterpret_cast<const char*>(bytes_.data() + pos_), i - pos_);
        pos_ = i + 1;
        return s;
      }
    }
    ok_ = false;
    return {};
  }
  /// The next `n` bytes as a view.
  std::span<const std::uint8_t> bytes(std::size_t n) noexcept {
    if (!take(n)) return {};
    return bytes_.subspan(pos_ - n, n);
  }

 private:
  bool take(std::size_t n) noexcept {
    if (!ok_ || bytes_.size() - pos_ < n) {
      ok_ = false;
      return false;
    }
    pos_ += n;
    return true;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> buffer) noexcept : buffer_(buffer) {}

  bool ok() const noexcept { return ok_; }
  std::size_t size() const noexcept { return size_; }
  std::span<const std::uint8_t> written() const noexcept { return {buffer_.data(), size_}; }

  void u8(std::uint8_t v) noexcept {
    if (!room(1)) return;
    buffer_[size_++] = v;
  }
  void u16(std::uint16_t v) noexcept {
    if (!room(2)) return;
    buffer_[size_++] = static_cast<std::uint8_t>(v & 0xFFU);
    buffer_[size_++] = static_cast<std::uint8_t>(v >> 8U);
  }
  void s16(std::int16_t v) noexcept { u16(static_cast<std::uint16_t>(v)); }
  void bytes(std::span<const std::uint8_t> b) noexcept {
    if (!room(b.size())) return;
    for (const std::uint8_t x : b) buffer_[size_++] = x;
  }
  /// Characters then a NUL; a string holding a NUL could not be read back, so it fails.
  void cstring(std::string_view s) noexcept {
    if (s.find('\0') != std::string_view::npos) ok_ = false;
    if (!room(s.size() + 1)) return;
    for (const char c : s) buffer_[size_++] = static_cast<std::uint8_t>(c);
    buffer_[size_++] = 0;
  }

 private:
  bool room(std::size_t n) noexcept {
    if (!ok_ || buffer_.size() - size_ < n) {
      ok_ = false;
      return false;
    }
    return true;
  }

  std::span<std::uint8_t> buffer_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

}  // namespace fastnav::pioneer::detail
