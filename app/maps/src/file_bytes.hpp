#pragma once
// Reading a whole file into memory with a size cap, and the small helpers every loader uses to
// build its error values. Internal to app/maps.
#include <cstddef>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <utility>

#include "fastnav/maps/movingai.hpp"

namespace fastnav::maps::detail {

/// Far above any real map file; stops /dev/zero and the like.
inline constexpr std::size_t max_file_bytes = std::size_t{1} << 28;

/// Reads a whole file (at most `limit` bytes). On failure returns false and sets `error`
/// (without the path: "cannot open file: No such file or directory"). Time O(file size).
bool read_file_bytes(const std::string& path, std::string& out, std::string& error, std::size_t limit = max_file_bytes);

template <class T>
hal::Result<T> fail(std::string message) {
  hal::Result<T> r;
  r.error = std::move(message);
  return r;
}

template <class T>
hal::Result<T> success(T value) {
  hal::Result<T> r;
  r.value = std::move(value);
  return r;
}

/// The first bytes of a file (up to 64), or false with an error without the path.
bool read_file_head(const std::string& path, std::string& head, std::string& error);

/// The first non-blank token of a text, after a UTF-8 byte order mark if there is one.
std::string_view first_token(std::string_view s) noexcept;

/// A field echoed in an error: quoted and cut short, so a huge token cannot make a huge message.
std::string quote(std::string_view s);

/// "line N: message".
std::string at_line(std::size_t line, const std::string& message);

/// Prefixes a failed result's error with "path: "; a success passes through.
template <class T>
hal::Result<T> with_path(const std::string& path, hal::Result<T> r) {
  if (!r) r.error = path + ": " + r.error;
  return r;
}

/// Runs `body` (which returns hal::Result<T>) and turns any exception into an error value:
/// "out of memory" for std::bad_alloc, else the exception's text. Never throws.
template <class T, class Body>
hal::Result<T> guard(Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    hal::Result<T> r;
    try {
      r.error = "out of memory";
    } catch (...) {
    }
    return r;
  } catch (const std::exception& e) {
    hal::Result<T> r;
    try {
      r.error = e.what();
    } catch (...) {
    }
    return r;
  } catch (...) {
    hal::Result<T> r;
    try {
      r.error = "unexpected failure";
    } catch (...) {
    }
    return r;
  }
}

/// guard(), with "path: " before an error that does not already start with it.
template <class T, class Body>
hal::Result<T> guard_path(const std::string& path, Body&& body) noexcept {
  hal::Result<T> r = guard<T>(std::forward<Body>(body));
  if (!r && r.error.compare(0, path.size(), path) != 0) {
    try {
      r.error = path + ": " + r.error;
    } catch (...) {  // out of memory: keep the message without the path
    }
  }
  return r;
}

/// Runs a writer's `body` (returning its error text, empty on success); an exception becomes
/// "cannot write PATH: out of memory" (or its text). Never throws.
template <class Body>
std::string guard_write(const std::string& path, Body&& body) noexcept {
  try {
    try {
      return body();
    } catch (const std::bad_alloc&) {
      return "cannot write " + path + ": out of memory";
    } catch (const std::exception& e) {
      return "cannot write " + path + ": " + e.what();
    }
  } catch (...) {
    return "cannot write: out of memory";
  }
}

}  // namespace fastnav::maps::detail
